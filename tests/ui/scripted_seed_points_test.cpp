// `meshwire --trace-seed-points` against `meshwire-cli trace --seed-points` (surface-point seeds):
// the GUI's scripted clicks at surface points save a session whose seeds keep those points and
// whose path is the CLI's vertex_path, and the CLI's refined curve starts and ends on them.
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>
#include <nlohmann/json.hpp>

#include "gui_test_registry.h"
#include "gui_test_support.h"

class ScriptedSeedPointsTest : public QObject {
  Q_OBJECT

 private slots:
  void guiSessionKeepsTheCliSeedPoints() {
#if !defined(MESHWIRE_GUI_EXE) || !defined(MESHWIRE_CLI_EXE)
    QSKIP("meshwire or meshwire-cli is not built");
#else
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString mesh = dir.filePath("molar.off");
    const meshwire::core::SampleMesh molar = meshwire::test::writeSmallMolar(mesh.toStdString());
    const auto triangles = static_cast<int>(molar.geometry.triangles.size());
    const int t0 = triangles / 4, t1 = (3 * triangles) / 4;
    const std::vector<std::array<double, 2> > weights = {{0.3, 0.25}, {0.2, 0.45}};
    const QString points = QString("%1:0.3:0.25,%2:0.2:0.45").arg(t0).arg(t1);

    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("MESHWIRE_RECOVERY_FILE", dir.filePath("recovery.json"));
    const QString dump = dir.filePath("session.json");
    QProcess gui;
    gui.setProcessEnvironment(env);
    gui.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    gui.start(MESHWIRE_GUI_EXE, {mesh, "--no-snap", "--method", "livewire", "--trace-seed-points",
                                 points, "--finish-trace", "--dump-session", dump});
    QVERIFY(gui.waitForFinished(120000));
    QCOMPARE(gui.exitCode(), 0);
    QFile file(dump);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const nlohmann::json session = nlohmann::json::parse(file.readAll().toStdString());

    QProcess cli;
    cli.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    cli.start(MESHWIRE_CLI_EXE, {"trace", mesh, "--method", "livewire", "--seed-points", points});
    QVERIFY(cli.waitForFinished(120000));
    QCOMPARE(cli.exitCode(), 0);
    const nlohmann::json traced = nlohmann::json::parse(cli.readAllStandardOutput().toStdString());

    QCOMPARE(session["features"].size(), size_t{1});
    const nlohmann::json& feature = session["features"][0];
    QCOMPARE(feature["seeds"].size(), size_t{2});
    std::vector<int64_t> path;
    for (const auto& segment : feature["segments"])
      for (const auto& v : segment)
        if (path.empty() || path.back() != v.get<int64_t>()) path.push_back(v.get<int64_t>());
    QVERIFY2(path == traced["vertex_path"].get<std::vector<int64_t> >(), traced.dump().c_str());
    const nlohmann::json& refined = traced["refined_points"];
    QVERIFY(refined.size() >= 2);
    for (size_t i = 0; i < 2; ++i) {
      const nlohmann::json& point = feature["seeds"][i]["point"];
      QVERIFY2(point.is_object(), feature.dump().c_str());
      QCOMPARE(point["triangle"].get<int>(), i == 0 ? t0 : t1);
      const auto b = point["barycentric"].get<std::vector<double> >();
      const double b1 = weights[i][0], b2 = weights[i][1];
      QVERIFY(std::abs(b[0] - (1.0 - b1 - b2)) < 1e-12 && std::abs(b[1] - b1) < 1e-12 &&
              std::abs(b[2] - b2) < 1e-12);
      // The CLI's curve starts and ends on the very points the GUI's seeds hold.
      const nlohmann::json& end = i == 0 ? refined.front() : refined.back();
      QCOMPARE(end["triangle"].get<int>(), point["triangle"].get<int>());
      const auto e = end["barycentric"].get<std::vector<double> >();
      for (size_t k = 0; k < 3; ++k) QVERIFY(std::abs(e[k] - b[k]) < 1e-12);
    }
#endif
  }
};

MESHWIRE_GUI_TEST(ScriptedSeedPointsTest);
#include "scripted_seed_points_test.moc"
