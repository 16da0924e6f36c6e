// The tools panel: snapping (paper 3.4.1: on/off, strategy, radius or hops), the wrapping
// method (3.4.2), the livelane window radius, smoothing (3.4.3) and the drawing toggles.
#pragma once

#include <QWidget>

#include "ui/document/document.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QSpinBox;

namespace meshwire::ui {

class ToolsPanel : public QWidget {
  Q_OBJECT

 public:
  explicit ToolsPanel(QWidget* parent = nullptr);

  void setSettings(const ToolSettings& settings);  // no signal
  ToolSettings settings() const;

  QComboBox* methodBox() const { return method_; }
  QCheckBox* snapBox() const { return snap_; }

 signals:
  void settingsChanged(const meshwire::ui::ToolSettings& settings);

 private:
  void emitChanged();
  void updateEnabled();

  QCheckBox* snap_;
  QCheckBox* keepSign_;
  QComboBox* strategy_;
  QDoubleSpinBox* radiusEdges_;
  QSpinBox* hops_;
  QComboBox* method_;
  QDoubleSpinBox* windowEdges_;
  QComboBox* smoothing_;
  QCheckBox* refine_;
  QComboBox* retrace_;
  QCheckBox* tree_;
  QCheckBox* trajectory_;
  ToolSettings base_;
  bool updating_ = false;
};

}  // namespace meshwire::ui
