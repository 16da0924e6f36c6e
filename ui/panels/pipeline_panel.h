// The pipeline panel: the field parameters of paper Secs. 3.2-3.3 (curvature kind, blur, sigma,
// threshold, eq. 5 weights, cost mode, length term) with the computation's progress and cancel.
#pragma once

#include <QWidget>

#include "core/fields/field_options.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;

namespace meshwire::ui {

class PipelinePanel : public QWidget {
  Q_OBJECT

 public:
  explicit PipelinePanel(QWidget* parent = nullptr);

  // Shows options without emitting optionsChanged.
  void setOptions(const core::FieldOptions& options);
  core::FieldOptions options() const;

  // Progress in [0, 1] while computing; busy false hides the bar and the cancel button.
  void setBusy(bool busy);
  void setProgress(double fraction);
  void setStatus(const QString& text);

  QComboBox* curvatureBox() const { return curvature_; }
  QDoubleSpinBox* wzBox() const { return wz_; }

 signals:
  void optionsChanged(const meshwire::core::FieldOptions& options);
  void cancelRequested();

 private:
  void emitChanged();

  QComboBox* curvature_;
  QComboBox* blur_;
  QSpinBox* rings_;
  QCheckBox* sigmaOverride_;
  QDoubleSpinBox* sigma_;
  QDoubleSpinBox* sigmaTable_[4];
  QDoubleSpinBox* threshold_;
  QDoubleSpinBox* wz_;
  QDoubleSpinBox* wd_;
  QDoubleSpinBox* wg_;
  QComboBox* cost_;
  QCheckBox* lengthOverride_;
  QDoubleSpinBox* length_;
  QDoubleSpinBox* colorWeight_;
  QProgressBar* progress_;
  QPushButton* cancel_;
  QLabel* status_;
  bool updating_ = false;
};

}  // namespace meshwire::ui
