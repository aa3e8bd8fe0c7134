// Plugins > Identifier: an identifier chosen in the console's menu takes effect on the next frame.
// The console runs the simulator on a ring of flashing LEDs with the geometry identifier; the
// operator picks "flashing"; from the first frame of the rebuilt pipeline on, no identity is
// decided by layout any more, and the codes name the ring's LEDs.
#include <QtTest>

#include <QElapsedTimer>
#include <QJsonObject>
#include <QMenu>
#include <QMenuBar>

#include "docksight/ui/session/result_dispatcher.hpp"
#include "docksight/ui/shell/console_options.hpp"
#include "docksight/ui/shell/main_window.hpp"

using namespace docksight;

namespace {

// The entry whose label begins with the plugin id (the menu shows "id  —  description").
QAction* menuAction(QMenuBar* bar, const QString& menu_title, const QString& submenu_title, const QString& id) {
  for (QAction* top : bar->actions()) {
    if (top->text() != menu_title || !top->menu()) continue;
    for (QAction* sub : top->menu()->actions()) {
      if (sub->text() != submenu_title || !sub->menu()) continue;
      for (QAction* action : sub->menu()->actions())
        if (action->text().startsWith(id + QStringLiteral("  "))) return action;
    }
  }
  return nullptr;
}

bool hasMethod(const core::FrameResult& result, const std::string& method) {
  for (const auto& identity : result.identities)
    if (identity.method == method) return true;
  return false;
}

}  // namespace

class TestIdentifierSwap : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void chosenIdentifierTakesEffectOnTheNextFrame() {
    auto registry = ui::makeDefaultRegistry();
    const core::PluginInfo* flashing = registry->find(core::PluginKind::Identifier, "flashing");
    QVERIFY2(flashing != nullptr, "the flashing identifier plugin must be built");
    ui::MainWindow window(registry);
    window.resize(1200, 800);
    window.show();
    auto configuration = ui::consoleDefaultConfiguration();
    QVERIFY2(configuration.isOk(), configuration.isOk() ? "" : configuration.error().c_str());
    configuration->identifier = "geometry";
    QJsonObject& simulator = configuration->parameters["simulator"];
    simulator.insert("scenario", "static");
    simulator.insert("uuv_model", "models/dock-ring-8white-flashing.json");
    simulator.insert("flashing", true);
    simulator.insert("flash_dim_fraction", 0.3);
    QSignalSpy results(window.dispatcher(), &ui::ResultDispatcher::resultReady);
    QVERIFY(window.runConfiguration(configuration.value()));
    QVERIFY(results.wait(10000));

    QAction* choice = menuAction(window.menuBar(), QStringLiteral("&Plugins"), QStringLiteral("Identifier"),
                                 QStringLiteral("flashing"));
    QVERIFY2(choice != nullptr, "no Plugins > Identifier > flashing entry");
    std::uint64_t last_old_sequence = 0;
    for (const auto& args : results) last_old_sequence = args.at(0).value<std::shared_ptr<const core::FrameResult>>()->sequence;
    results.clear();
    choice->trigger();
    QVERIFY(window.session() != nullptr);
    QCOMPARE(window.session()->configuration().identifier, std::string("flashing"));

    // The rebuilt pipeline numbers its frames from 0 again: from its first result on, no frame
    // is identified by layout.
    bool new_session = false;
    bool named_by_code = false;
    QElapsedTimer timer;
    timer.start();
    std::size_t seen = 0;
    while (!named_by_code && timer.elapsed() < 30000) {
      if (results.size() <= static_cast<qsizetype>(seen)) {
        results.wait(1000);
        continue;
      }
      const auto result = results.at(static_cast<qsizetype>(seen++)).at(0).value<std::shared_ptr<const core::FrameResult>>();
      if (!new_session && result->sequence <= last_old_sequence) new_session = true;
      if (!new_session) continue;
      QVERIFY2(!hasMethod(*result, "layout") && !hasMethod(*result, "homing guess"),
               qPrintable(QString("frame %1 of the new pipeline was identified by geometry").arg(result->sequence)));
      named_by_code = hasMethod(*result, "flash code");
    }
    QVERIFY2(new_session, "no result from the rebuilt pipeline");
    QVERIFY2(named_by_code, "the flash codes named no LED within 30 s");
    window.close();
  }
};

QTEST_MAIN(TestIdentifierSwap)
#include "tst_identifier_swap.moc"
