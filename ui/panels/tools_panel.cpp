#include "ui/panels/tools_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QSpinBox>

namespace meshwire::ui {

ToolsPanel::ToolsPanel(QWidget* parent) : QWidget(parent) {
  auto* form = new QFormLayout(this);
  form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
  snap_ = new QCheckBox(tr("snap the cursor to features"));
  form->addRow(tr("Snapping"), snap_);
  strategy_ = new QComboBox;
  for (auto s :
       {core::SnapStrategy::Adjacent, core::SnapStrategy::Euclidean, core::SnapStrategy::Hops})
    strategy_->addItem(QString::fromStdString(core::toString(s)), static_cast<int>(s));
  form->addRow(tr("Strategy"), strategy_);
  radiusEdges_ = new QDoubleSpinBox;
  radiusEdges_->setRange(0.0, 50.0);
  radiusEdges_->setSingleStep(0.5);
  radiusEdges_->setSpecialValueText(tr("one-ring (paper)"));
  radiusEdges_->setSuffix(tr(" L"));
  radiusEdges_->setKeyboardTracking(false);
  form->addRow(tr("Radius"), radiusEdges_);
  hops_ = new QSpinBox;
  hops_->setRange(1, 20);
  hops_->setKeyboardTracking(false);
  form->addRow(tr("Hops"), hops_);
  keepSign_ = new QCheckBox(tr("as the first seed (groove, ridge)"));
  keepSign_->setToolTip(
      tr("Later seeds of a feature snap to vertices of its first seed's curvature sign "
         "(meshwire-cli trace --snap-keep-sign)"));
  form->addRow(tr("Seed kind"), keepSign_);
  method_ = new QComboBox;
  for (auto m :
       {core::WrapMethod::Scissors, core::WrapMethod::Livewire, core::WrapMethod::Livelane})
    method_->addItem(QString::fromStdString(core::toString(m)), static_cast<int>(m));
  form->addRow(tr("Method"), method_);
  windowEdges_ = new QDoubleSpinBox;
  windowEdges_->setRange(1.0, 200.0);
  windowEdges_->setSingleStep(1.0);
  windowEdges_->setSuffix(tr(" L"));
  windowEdges_->setKeyboardTracking(false);
  windowEdges_->setToolTip(tr("Livelane window radius wd in mean edge lengths"));
  form->addRow(tr("Window wd"), windowEdges_);
  smoothing_ = new QComboBox;
  for (auto m : {core::SmoothMode::None, core::SmoothMode::BSpline, core::SmoothMode::SeedSpline})
    smoothing_->addItem(QString::fromStdString(core::smoothModeName(m)), static_cast<int>(m));
  form->addRow(tr("Smoothing"), smoothing_);
  refine_ = new QCheckBox(tr("cross triangles (--refine)"));
  refine_->setToolTip(
      tr("Committed lines cross triangles along the feature's cost minimum "
         "(ALGORITHMS.md section 8) instead of following mesh edges"));
  form->addRow(tr("Refinement"), refine_);
  retrace_ = new QComboBox;
  for (auto m : {core::RetraceMode::Auto, core::RetraceMode::On, core::RetraceMode::Off})
    retrace_->addItem(QString::fromStdString(core::toString(m)), static_cast<int>(m));
  retrace_->setToolTip(
      tr("Finished lines traced again along the crease a profile fit across them finds "
         "(--retrace); auto: on meshes with height noise, and on noise-free meshes where "
         "the line crosses triangles rather than following a crease of mesh edges"));
  form->addRow(tr("Second pass"), retrace_);
  tree_ = new QCheckBox(tr("scissors shortest-path tree"));
  trajectory_ = new QCheckBox(tr("snapping trajectory"));
  form->addRow(tr("Show"), tree_);
  form->addRow(QString(), trajectory_);
  setSettings({});

  for (QComboBox* box : {strategy_, method_, smoothing_, retrace_})
    connect(box, &QComboBox::currentIndexChanged, this, &ToolsPanel::emitChanged);
  for (QCheckBox* box : {snap_, keepSign_, refine_, tree_, trajectory_})
    connect(box, &QCheckBox::toggled, this, &ToolsPanel::emitChanged);
  connect(radiusEdges_, &QDoubleSpinBox::valueChanged, this, &ToolsPanel::emitChanged);
  connect(windowEdges_, &QDoubleSpinBox::valueChanged, this, &ToolsPanel::emitChanged);
  connect(hops_, &QSpinBox::valueChanged, this, &ToolsPanel::emitChanged);
}

void ToolsPanel::setSettings(const ToolSettings& s) {
  updating_ = true;
  base_ = s;
  snap_->setChecked(s.snap);
  strategy_->setCurrentIndex(strategy_->findData(static_cast<int>(s.snapOptions.strategy)));
  radiusEdges_->setValue(s.snapOptions.radiusEdges.value_or(0.0));
  hops_->setValue(s.snapOptions.hops);
  keepSign_->setChecked(s.snapOptions.keepFeatureSign);
  method_->setCurrentIndex(method_->findData(static_cast<int>(s.method)));
  windowEdges_->setValue(s.windowEdges);
  smoothing_->setCurrentIndex(smoothing_->findData(static_cast<int>(s.smoothing)));
  refine_->setChecked(s.refine == core::RefineMode::Feature);
  retrace_->setCurrentIndex(retrace_->findData(static_cast<int>(s.retrace)));
  tree_->setChecked(s.showTree);
  trajectory_->setChecked(s.showTrajectory);
  updateEnabled();
  updating_ = false;
}

ToolSettings ToolsPanel::settings() const {
  ToolSettings s = base_;
  s.snap = snap_->isChecked();
  s.snapOptions.strategy = static_cast<core::SnapStrategy>(strategy_->currentData().toInt());
  s.snapOptions.radius.reset();
  s.snapOptions.radiusEdges.reset();
  if (radiusEdges_->value() > 0.0) s.snapOptions.radiusEdges = radiusEdges_->value();
  s.snapOptions.hops = hops_->value();
  s.snapOptions.keepFeatureSign = keepSign_->isChecked();
  s.method = static_cast<core::WrapMethod>(method_->currentData().toInt());
  s.window.reset();
  s.windowEdges = windowEdges_->value();
  s.smoothing = static_cast<core::SmoothMode>(smoothing_->currentData().toInt());
  s.refine = refine_->isChecked() ? core::RefineMode::Feature : core::RefineMode::None;
  s.retrace = static_cast<core::RetraceMode>(retrace_->currentData().toInt());
  s.showTree = tree_->isChecked();
  s.showTrajectory = trajectory_->isChecked();
  return s;
}

void ToolsPanel::updateEnabled() {
  const auto strategy = static_cast<core::SnapStrategy>(strategy_->currentData().toInt());
  strategy_->setEnabled(snap_->isChecked());
  radiusEdges_->setEnabled(snap_->isChecked() && strategy == core::SnapStrategy::Euclidean);
  hops_->setEnabled(snap_->isChecked() && strategy == core::SnapStrategy::Hops);
  const auto method = static_cast<core::WrapMethod>(method_->currentData().toInt());
  keepSign_->setEnabled(snap_->isChecked() && method != core::WrapMethod::Livelane);
  windowEdges_->setEnabled(method == core::WrapMethod::Livelane);
  tree_->setEnabled(method == core::WrapMethod::Scissors);
}

void ToolsPanel::emitChanged() {
  updateEnabled();
  if (!updating_) {
    base_ = settings();
    emit settingsChanged(base_);
  }
}

}  // namespace meshwire::ui
