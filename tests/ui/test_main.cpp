// Runs every registered GUI test class. The OpenGL surface format must be the default before
// the QApplication exists, which QTEST_MAIN cannot arrange.
#include <QApplication>
#include <QStandardPaths>
#include <QTest>

#include "gui_test_registry.h"
#include "ui/log/log_sink.h"
#include "ui/view/vtk_view_widget.h"

int main(int argc, char** argv) {
  meshwire::ui::VtkViewWidget::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QApplication::setOrganizationName(QStringLiteral("meshwire-tests"));
  QApplication::setApplicationName(QStringLiteral("meshwire_tests_ui"));
  // Recent files and other settings go to a throw-away location.
  QStandardPaths::setTestModeEnabled(true);
  meshwire::ui::installVtkLogRouting();
  // `meshwire_tests_ui [TestClass [QtTest options and functions]]`: one class, or all of them.
  QStringList args = QApplication::arguments();
  QString onlyClass;
  if (args.size() > 1 && !args[1].startsWith(QLatin1Char('-'))) {
    onlyClass = args.takeAt(1);
  }
  int failures = 0;
  int ran = 0;
  for (const auto& factory : meshwire::test::guiTests()) {
    std::unique_ptr<QObject> test = factory();
    if (!onlyClass.isEmpty() && onlyClass != QLatin1String(test->metaObject()->className())) {
      continue;
    }
    ++ran;
    failures += QTest::qExec(test.get(), args);
  }
  if (ran == 0) {
    qCritical("no GUI test class named %s", qPrintable(onlyClass));
    return 1;
  }
  return failures == 0 ? 0 : 1;
}
