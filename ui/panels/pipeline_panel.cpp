#include "ui/panels/pipeline_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

namespace meshwire::ui {

namespace {

QDoubleSpinBox* spin(double lo, double hi, double step, int decimals) {
  auto* box = new QDoubleSpinBox;
  box->setRange(lo, hi);
  box->setSingleStep(step);
  box->setDecimals(decimals);
  box->setKeyboardTracking(false);
  return box;
}

}  // namespace

PipelinePanel::PipelinePanel(QWidget* parent) : QWidget(parent) {
  auto* form = new QFormLayout;
  form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
  curvature_ = new QComboBox;
  for (auto kind :
       {core::CurvatureKind::Normal, core::CurvatureKind::Circle, core::CurvatureKind::CirclePaper,
        core::CurvatureKind::Mean, core::CurvatureKind::Gauss})
    curvature_->addItem(QString::fromStdString(core::toString(kind)), static_cast<int>(kind));
  form->addRow(tr("Curvature"), curvature_);
  blur_ = new QComboBox;
  for (auto mode : {core::BlurMode::Normalized, core::BlurMode::Paper, core::BlurMode::None})
    blur_->addItem(QString::fromStdString(core::toString(mode)), static_cast<int>(mode));
  form->addRow(tr("Blur"), blur_);
  rings_ = new QSpinBox;
  rings_->setRange(1, 5);
  rings_->setKeyboardTracking(false);
  form->addRow(tr("Blur rings"), rings_);
  auto* sigmaRow = new QHBoxLayout;
  sigmaOverride_ = new QCheckBox(tr("override"));
  sigmaOverride_->setToolTip(
      tr("Override the paper's Table 1 sigma (units of L in normalized "
         "blur, model units in paper blur)"));
  sigma_ = spin(0.001, 1000.0, 0.1, 3);
  sigma_->setValue(1.0);
  sigma_->setEnabled(false);
  sigmaRow->addWidget(sigmaOverride_);
  sigmaRow->addWidget(sigma_);
  form->addRow(tr("Sigma"), sigmaRow);
  // Table 1, editable: sigma for neighbourhoods of k <= 7, <= 16, <= 36 and more vertices,
  // two by two: four in a row made this the panel's widest row and squeezed the 3D view.
  auto* tableRow = new QGridLayout;
  const char* ranges[4] = {"k<=7", "k<=16", "k<=36", "k>36"};
  for (int i = 0; i < 4; ++i) {
    sigmaTable_[i] = spin(0.001, 1000.0, 0.05, 3);
    sigmaTable_[i]->setToolTip(tr("Table 1 sigma for %1").arg(ranges[i]));
    tableRow->addWidget(sigmaTable_[i], i / 2, i % 2);
  }
  form->addRow(tr("Table 1"), tableRow);
  threshold_ = spin(0.0, 1.0, 0.05, 3);
  form->addRow(tr("Threshold"), threshold_);
  wz_ = spin(0.0, 10.0, 0.05, 3);
  wd_ = spin(0.0, 10.0, 0.05, 3);
  wg_ = spin(0.0, 10.0, 0.05, 3);
  form->addRow(tr("Weight wz"), wz_);
  form->addRow(tr("Weight wd"), wd_);
  form->addRow(tr("Weight wg"), wg_);
  cost_ = new QComboBox;
  for (auto mode : {core::CostMode::Default, core::CostMode::Paper, core::CostMode::Length,
                    core::CostMode::EdgeBac, core::CostMode::Robust, core::CostMode::Scaled,
                    core::CostMode::ScaledRobust, core::CostMode::Aniso, core::CostMode::MultiScale,
                    core::CostMode::Peak})
    cost_->addItem(QString::fromStdString(core::toString(mode)), static_cast<int>(mode));
  form->addRow(tr("Cost"), cost_);
  // --color-weight: attraction to painted lines (ALGORITHMS.md section 3); 0 = off.
  colorWeight_ = spin(0.0, 10.0, 0.25, 2);
  colorWeight_->setSpecialValueText(tr("off"));
  colorWeight_->setToolTip(
      tr("Attraction to painted lines in the scan's vertex colours "
         "(meshwire-cli --color-weight); 0 = off"));
  form->addRow(tr("Colour weight"), colorWeight_);
  auto* lengthRow = new QHBoxLayout;
  lengthOverride_ = new QCheckBox(tr("override"));
  length_ = spin(0.0, 100.0, 0.01, 3);
  length_->setEnabled(false);
  lengthRow->addWidget(lengthOverride_);
  lengthRow->addWidget(length_);
  form->addRow(tr("Length term"), lengthRow);

  progress_ = new QProgressBar;
  progress_->setRange(0, 100);
  cancel_ = new QPushButton(tr("Cancel"));
  status_ = new QLabel;
  status_->setWordWrap(true);
  auto* busyRow = new QHBoxLayout;
  busyRow->addWidget(progress_);
  busyRow->addWidget(cancel_);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addLayout(busyRow);
  layout->addWidget(status_);
  layout->addStretch();
  setBusy(false);
  setOptions({});

  for (QComboBox* box : {curvature_, blur_, cost_})
    connect(box, &QComboBox::currentIndexChanged, this, &PipelinePanel::emitChanged);
  connect(rings_, &QSpinBox::valueChanged, this, &PipelinePanel::emitChanged);
  for (QDoubleSpinBox* box : {sigma_, threshold_, wz_, wd_, wg_, length_, colorWeight_,
                              sigmaTable_[0], sigmaTable_[1], sigmaTable_[2], sigmaTable_[3]})
    connect(box, &QDoubleSpinBox::valueChanged, this, &PipelinePanel::emitChanged);
  connect(sigmaOverride_, &QCheckBox::toggled, this, [this](bool on) {
    sigma_->setEnabled(on);
    emitChanged();
  });
  connect(lengthOverride_, &QCheckBox::toggled, this, [this](bool on) {
    length_->setEnabled(on);
    emitChanged();
  });
  connect(cancel_, &QPushButton::clicked, this, &PipelinePanel::cancelRequested);
}

void PipelinePanel::setOptions(const core::FieldOptions& o) {
  updating_ = true;
  curvature_->setCurrentIndex(curvature_->findData(static_cast<int>(o.curvature.kind)));
  blur_->setCurrentIndex(blur_->findData(static_cast<int>(o.blur.mode)));
  rings_->setValue(o.blur.rings);
  sigmaOverride_->setChecked(o.blur.sigma.has_value());
  sigma_->setEnabled(o.blur.sigma.has_value());
  if (o.blur.sigma) sigma_->setValue(*o.blur.sigma);
  for (int i = 0; i < 4; ++i) sigmaTable_[i]->setValue(o.blur.sigmaTable[i]);
  threshold_->setValue(o.cost.threshold);
  wz_->setValue(o.cost.wz);
  wd_->setValue(o.cost.wd);
  wg_->setValue(o.cost.wg);
  cost_->setCurrentIndex(cost_->findData(static_cast<int>(o.cost.mode)));
  colorWeight_->setValue(o.cost.colorWeight);
  lengthOverride_->setChecked(o.cost.lengthWeight.has_value());
  length_->setEnabled(o.cost.lengthWeight.has_value());
  length_->setValue(o.cost.lengthWeight.value_or(core::effectiveLengthWeight(o.cost)));
  updating_ = false;
}

core::FieldOptions PipelinePanel::options() const {
  core::FieldOptions o;
  o.curvature.kind = static_cast<core::CurvatureKind>(curvature_->currentData().toInt());
  o.blur.mode = static_cast<core::BlurMode>(blur_->currentData().toInt());
  o.blur.rings = rings_->value();
  if (sigmaOverride_->isChecked()) o.blur.sigma = sigma_->value();
  for (int i = 0; i < 4; ++i) o.blur.sigmaTable[i] = sigmaTable_[i]->value();
  o.cost.threshold = threshold_->value();
  o.cost.wz = wz_->value();
  o.cost.wd = wd_->value();
  o.cost.wg = wg_->value();
  o.cost.mode = static_cast<core::CostMode>(cost_->currentData().toInt());
  o.cost.colorWeight = colorWeight_->value();
  if (lengthOverride_->isChecked()) o.cost.lengthWeight = length_->value();
  return o;
}

void PipelinePanel::emitChanged() {
  if (!updating_) emit optionsChanged(options());
}

void PipelinePanel::setBusy(bool busy) {
  progress_->setVisible(busy);
  cancel_->setVisible(busy);
  if (busy) progress_->setValue(0);
}

void PipelinePanel::setProgress(double fraction) {
  progress_->setValue(static_cast<int>(fraction * 100.0 + 0.5));
}

void PipelinePanel::setStatus(const QString& text) { status_->setText(text); }

}  // namespace meshwire::ui
