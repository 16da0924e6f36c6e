// Registry of the Qt Test classes of the GUI test executable: each test file registers its
// class; test_main runs them all inside one QApplication (created after the surface format).
#pragma once

#include <QObject>
#include <functional>
#include <memory>
#include <vector>

namespace meshwire::test {

using GuiTestFactory = std::function<std::unique_ptr<QObject>()>;

inline std::vector<GuiTestFactory>& guiTests() {
  static std::vector<GuiTestFactory> tests;
  return tests;
}

template <typename T>
bool registerGuiTest() {
  guiTests().push_back([] { return std::make_unique<T>(); });
  return true;
}

}  // namespace meshwire::test

#define MESHWIRE_GUI_TEST(Class) \
  static const bool meshwire_registered_##Class = ::meshwire::test::registerGuiTest<Class>()
