// Collects VTK messages during one read or write so they can become exceptions.
#include "vtkfilters/vtk_error_capture.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkLogger.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>

namespace meshwire::vtk {

class CapturingOutputWindow : public vtkOutputWindow {
 public:
  static CapturingOutputWindow* New();
  vtkTypeMacro(CapturingOutputWindow, vtkOutputWindow) ScopedVtkErrorCapture* owner = nullptr;

  void DisplayText(const char* text) override { add(text, false); }
  void DisplayErrorText(const char* text) override { add(text, true); }
  void DisplayWarningText(const char* text) override { add(text, false); }
  void DisplayGenericWarningText(const char* text) override { add(text, false); }
  void DisplayDebugText(const char*) override {}

 private:
  void add(const char* text, bool error) {
    if (!owner || !text) return;
    (error ? owner->errors_ : owner->warnings_).push_back(stripVtkPrefix(text));
  }
};
vtkStandardNewMacro(CapturingOutputWindow);

std::string stripVtkPrefix(const std::string& message) {
  std::string text = message;
  // "ERROR: In file, line N\n" then "vtkClass (0x...): message"
  if (auto nl = text.find('\n'); nl != std::string::npos && text.rfind("ERROR", 0) == 0)
    text = text.substr(nl + 1);
  if (auto nl = text.find('\n'); nl != std::string::npos && text.rfind("Warning", 0) == 0)
    text = text.substr(nl + 1);
  if (text.rfind("vtk", 0) == 0) {
    if (auto colon = text.find("): "); colon != std::string::npos) text = text.substr(colon + 3);
  }
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  return text;
}

ScopedVtkErrorCapture::ScopedVtkErrorCapture() {
  // VTK 9 logs every error to stderr through vtkLogger as well as the output window.
  previousVerbosity_ = static_cast<int>(vtkLogger::GetCurrentVerbosityCutoff());
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  previous_ = vtkOutputWindow::GetInstance();
  auto window = vtkSmartPointer<CapturingOutputWindow>::New();
  window->owner = this;
  window_ = window;
  vtkOutputWindow::SetInstance(window_);
  callback_ = vtkSmartPointer<vtkCallbackCommand>::New();
  callback_->SetCallback(&ScopedVtkErrorCapture::onEvent);
  callback_->SetClientData(this);
}

ScopedVtkErrorCapture::~ScopedVtkErrorCapture() {
  for (auto& [object, tag] : observed_) object->RemoveObserver(tag);
  static_cast<CapturingOutputWindow*>(window_.GetPointer())->owner = nullptr;
  vtkOutputWindow::SetInstance(previous_);
  vtkLogger::SetStderrVerbosity(static_cast<vtkLogger::Verbosity>(previousVerbosity_));
}

void ScopedVtkErrorCapture::observe(vtkObject* object) {
  unsigned long errorTag = object->AddObserver(vtkCommand::ErrorEvent, callback_);
  unsigned long warningTag = object->AddObserver(vtkCommand::WarningEvent, callback_);
  observed_.emplace_back(object, errorTag);
  observed_.emplace_back(object, warningTag);
}

std::string ScopedVtkErrorCapture::errorText() const {
  std::string text;
  for (const std::string& e : errors_) {
    // The executive's follow-up ("Algorithm vtkXReader(0x..) returned failure for request:
    // <a dump of the request>") repeats that the reader failed; the reader's own error says why.
    if (e.find("returned failure for request") != std::string::npos && errors_.size() > 1) continue;
    if (!text.empty()) text += "; ";
    text += e;
  }
  return text;
}

void ScopedVtkErrorCapture::onEvent(vtkObject*, unsigned long event, void* clientData,
                                    void* callData) {
  auto* self = static_cast<ScopedVtkErrorCapture*>(clientData);
  std::string text = callData ? stripVtkPrefix(static_cast<const char*>(callData)) : "";
  (event == vtkCommand::ErrorEvent ? self->errors_ : self->warnings_).push_back(text);
}

}  // namespace meshwire::vtk
