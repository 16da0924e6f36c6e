// Nothing lost: the running `meshwire` is killed with SIGKILL mid-session;
// the next start recovers the autosaved session with every feature and seed.
#include <signal.h>
#include <sys/types.h>

#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>
#include <nlohmann/json.hpp>

#include "gui_test_registry.h"
#include "gui_test_support.h"

namespace {

nlohmann::json readJson(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) return nullptr;
  return nlohmann::json::parse(file.readAll().toStdString(), nullptr, false);
}

// What must survive: every feature's name, state, seeds (file ids and kinds) and segments.
nlohmann::json featuresOf(const nlohmann::json& session) {
  nlohmann::json out = nlohmann::json::array();
  if (!session.is_object() || !session.contains("features")) return out;
  for (const auto& f : session["features"])
    out.push_back({{"name", f["name"]},
                   {"closed", f["closed"]},
                   {"finished", f["finished"]},
                   {"seeds", f["seeds"]},
                   {"segments", f["segments"]}});
  return out;
}

}  // namespace

class CrashRecoveryTest : public QObject {
  Q_OBJECT

 private slots:
  void sigkillThenRecoverEverySeed() {
#ifndef MESHWIRE_GUI_EXE
    QSKIP("meshwire is not built");
#else
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString mesh = dir.filePath("molar.off");
    const meshwire::core::SampleMesh molar = meshwire::test::writeSmallMolar(mesh.toStdString());
    const QString recovery = dir.filePath("state/recovery.json");
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("MESHWIRE_RECOVERY_FILE", recovery);
    env.remove("MESHWIRE_RECOVERY_ACCEPT");

    // A session with one finished feature, then a second one traced by clicks, left open.
    QProcess first;
    first.setProcessEnvironment(env);
    first.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    first.start(MESHWIRE_GUI_EXE, {mesh, "--method", "livelane", "--trace-seeds", "1900,1960,2030",
                                   "--finish-trace"});
    QVERIFY(first.waitForStarted(10000));
    QElapsedTimer timer;
    timer.start();
    nlohmann::json saved;
    while (timer.elapsed() < 60000) {
      saved = readJson(recovery);
      if (featuresOf(saved).size() == 1 && saved["features"][0]["finished"] == true) break;
      if (first.state() != QProcess::Running) break;
      QTest::qWait(100);
    }
    QCOMPARE(featuresOf(saved).size(), size_t{1});
    QVERIFY(first.state() == QProcess::Running);
    ::kill(static_cast<pid_t>(first.processId()), SIGKILL);
    QVERIFY(first.waitForFinished(10000));
    QCOMPARE(first.exitStatus(), QProcess::CrashExit);
    QVERIFY(QFile::exists(recovery));

    // The second run recovers, adds an unfinished feature and is killed again mid-trace.
    QProcess second;
    second.setProcessEnvironment(env);
    second.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    second.start(MESHWIRE_GUI_EXE,
                 {"--recover", "--method", "livewire", "--trace-seeds", "1200,1500,1800,2100"});
    QVERIFY(second.waitForStarted(10000));
    timer.restart();
    while (timer.elapsed() < 60000) {
      saved = readJson(recovery);
      const auto features = featuresOf(saved);
      if (features.size() == 2 && features[1]["seeds"].size() == 4) break;
      if (second.state() != QProcess::Running) break;
      QTest::qWait(100);
    }
    const nlohmann::json before = featuresOf(saved);
    QCOMPARE(before.size(), size_t{2});
    QVERIFY(before[1]["seeds"].size() == 4);
    QVERIFY(before[1]["finished"] == false);
    ::kill(static_cast<pid_t>(second.processId()), SIGKILL);
    QVERIFY(second.waitForFinished(10000));

    // The next start offers the session back (accepted here by the environment variable) and
    // every feature and seed is there; its clean exit removes the recovery file.
    const QString dump = dir.filePath("recovered.json");
    QProcess third;
    env.insert("MESHWIRE_RECOVERY_ACCEPT", "1");
    third.setProcessEnvironment(env);
    third.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    third.start(MESHWIRE_GUI_EXE, {"--dump-session", dump});
    QVERIFY(third.waitForFinished(60000));
    QCOMPARE(third.exitStatus(), QProcess::NormalExit);
    QCOMPARE(third.exitCode(), 0);
    const nlohmann::json recovered = readJson(dump);
    QCOMPARE(QString::fromStdString(recovered["mesh"]["path"].get<std::string>()), mesh);
    QVERIFY2(featuresOf(recovered) == before, featuresOf(recovered).dump().c_str());
    QVERIFY(!QFile::exists(recovery));
#endif
  }
};

MESHWIRE_GUI_TEST(CrashRecoveryTest);
#include "crash_recovery_test.moc"
