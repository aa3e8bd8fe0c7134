# Unit tests of the pose outputs. They link the outputs' libraries and talk to sockets on
# 127.0.0.1 only.
docksight_add_qtest(tst_udp_output SOURCES tst_udp_output.cpp LIBRARIES docksight_udp_output LABELS outputs)
