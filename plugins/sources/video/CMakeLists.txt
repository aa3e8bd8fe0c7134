# videoio only (never highgui, which drags Qt 5 into the process).
find_package(OpenCV 4.6 REQUIRED COMPONENTS videoio)
docksight_add_plugin(docksight_source_video METADATA metadata.json
  NAMESPACE docksight::plugins::video
  SOURCES video_plugin.cpp video_source.cpp video_source.hpp frame_reader.hpp
          video_file_reader.cpp video_file_reader.hpp image_folder_reader.cpp image_folder_reader.hpp
          natural_order.cpp natural_order.hpp pixel_conversion.cpp pixel_conversion.hpp
  LIBRARIES opencv_videoio)
