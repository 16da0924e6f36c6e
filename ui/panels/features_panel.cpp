#include "ui/panels/features_panel.h"

#include <QCheckBox>
#include <QColorDialog>
#include <QGridLayout>
#include <QHeaderView>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <numbers>

#include "core/measure/curve_measure.h"

namespace meshwire::ui {

FeaturesPanel::FeaturesPanel(Document* document, QWidget* parent)
    : QWidget(parent), document_(document) {
  table_ = new QTableWidget(0, ColumnCount);
  table_->setHorizontalHeaderLabels(
      {tr("Name"), tr(""), tr("Kind"), tr("Seeds"), tr("Length"), tr("BAC"), tr("Turning")});
  table_->horizontalHeaderItem(BacColumn)->setToolTip(tr("Mean BAC along the path"));
  table_->horizontalHeaderItem(TurningColumn)
      ->setToolTip(tr("Total turning angle along the path, degrees"));
  table_->horizontalHeader()->setSectionResizeMode(NameColumn, QHeaderView::Stretch);
  table_->horizontalHeader()->setSectionResizeMode(ColorColumn, QHeaderView::ResizeToContents);
  table_->verticalHeader()->setVisible(false);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  delete_ = new QPushButton(tr("Delete"));
  reroute_ = new QPushButton(tr("Re-route"));
  reroute_->setToolTip(
      tr("Route the selected feature again through its seeds with the current weights"));
  rerouteAll_ = new QPushButton(tr("Re-route all"));
  rerouteAll_->setToolTip(tr("Route every finished feature again with the current weights"));
  measurements_ = new QPushButton(tr("Export CSV..."));
  measurements_->setToolTip(
      tr("Arc length, position, AC, BAC and turning at every point of the selected feature "
         "(of every feature when none is selected), as meshwire-cli measure --csv"));
  colorByBac_ = new QCheckBox(tr("Colour lines by BAC"));
  colorByBac_->setToolTip(tr("Colour each committed line by the blurred curvature along it"));
  region_ = new QPushButton(tr("Export region..."));
  region_->setToolTip(tr("Alt+click inside a closed feature selects its region"));
  // Two columns keep the dock narrow, so the 3D view keeps the window's width.
  auto* buttons = new QGridLayout;
  buttons->addWidget(delete_, 0, 0);
  buttons->addWidget(reroute_, 0, 1);
  buttons->addWidget(rerouteAll_, 1, 0);
  buttons->addWidget(measurements_, 1, 1);
  buttons->addWidget(region_, 2, 0, 1, 2);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(table_);
  layout->addLayout(buttons);
  layout->addWidget(colorByBac_);

  connect(table_, &QTableWidget::itemChanged, this, [this](QTableWidgetItem* item) {
    if (refreshing_) return;
    const int row = item->row();
    if (item->column() == NameColumn) {
      const bool visible = item->checkState() == Qt::Checked;
      if (visible != document_->features()[static_cast<size_t>(row)].visible)
        document_->setFeatureVisible(row, visible);
      else
        document_->renameFeature(row, item->text().toStdString());
    }
  });
  connect(table_, &QTableWidget::cellDoubleClicked, this, [this](int row, int column) {
    if (column != ColorColumn) return;
    const auto& c = document_->features()[static_cast<size_t>(row)].color;
    const QColor chosen = QColorDialog::getColor(QColor(c[0], c[1], c[2]), this);
    if (chosen.isValid())
      document_->setFeatureColor(
          row, {static_cast<uint8_t>(chosen.red()), static_cast<uint8_t>(chosen.green()),
                static_cast<uint8_t>(chosen.blue())});
  });
  connect(delete_, &QPushButton::clicked, this, [this] {
    if (const int row = selectedFeature(); row >= 0) document_->deleteFeature(row);
  });
  connect(reroute_, &QPushButton::clicked, this, [this] {
    if (const int row = selectedFeature(); row >= 0) document_->rerouteFeature(row);
  });
  connect(rerouteAll_, &QPushButton::clicked, this, [this] { document_->rerouteAll(); });
  connect(region_, &QPushButton::clicked, this, &FeaturesPanel::exportRegionRequested);
  connect(measurements_, &QPushButton::clicked, this,
          [this] { emit exportMeasurementsRequested(selectedFeature()); });
  connect(colorByBac_, &QCheckBox::toggled, this, [this](bool on) {
    if (refreshing_) return;
    ToolSettings tools = document_->toolSettings();
    tools.colorLinesByBac = on;
    document_->setToolSettings(tools);
  });
  refresh();
}

int FeaturesPanel::selectedFeature() const {
  const auto rows = table_->selectionModel()->selectedRows();
  return rows.isEmpty() ? -1 : rows.first().row();
}

void FeaturesPanel::refresh() {
  refreshing_ = true;
  const int selected = selectedFeature();
  const auto& features = document_->features();
  table_->setRowCount(static_cast<int>(features.size()));
  for (int i = 0; i < static_cast<int>(features.size()); ++i) {
    const Feature& f = features[static_cast<size_t>(i)];
    auto* name = new QTableWidgetItem(QString::fromStdString(f.name));
    name->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsEditable |
                   Qt::ItemIsUserCheckable);
    name->setCheckState(f.visible ? Qt::Checked : Qt::Unchecked);
    name->setToolTip(tr("Check: visible. Double-click: rename."));
    table_->setItem(i, NameColumn, name);
    auto* color = new QTableWidgetItem(QStringLiteral("  "));
    color->setBackground(QColor(f.color[0], f.color[1], f.color[2]));
    color->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
    color->setToolTip(tr("Double-click to change the colour"));
    table_->setItem(i, ColorColumn, color);
    QString kind = f.closed ? tr("closed") : tr("open");
    if (!f.finished) kind += tr(" (tracing)");
    auto* kindItem = new QTableWidgetItem(kind);
    kindItem->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
    table_->setItem(i, KindColumn, kindItem);
    int automatic = 0;
    for (const auto& s : f.seeds) automatic += s.kind == core::SeedKind::Automatic ? 1 : 0;
    auto* seeds = new QTableWidgetItem(
        automatic > 0
            ? QStringLiteral("%1 (+%2 auto)").arg(f.seeds.size() - automatic).arg(automatic)
            : QString::number(f.seeds.size()));
    seeds->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
    table_->setItem(i, SeedsColumn, seeds);
    auto* length = new QTableWidgetItem(QString::number(document_->featureLength(i), 'f', 3));
    length->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
    table_->setItem(i, LengthColumn, length);
    QString bac, turning;
    if (const auto m = document_->measureFeature(i)) {
      double sum = 0.0, turned = 0.0;
      for (double b : m->bac) sum += b;
      turned = core::totalTurning(m->turning, m->closed) * 180.0 / std::numbers::pi;
      bac = QString::number(sum / static_cast<double>(m->bac.size()), 'f', 3);
      turning = QString::number(turned, 'f', 0);
    }
    auto* bacItem = new QTableWidgetItem(bac);
    bacItem->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
    table_->setItem(i, BacColumn, bacItem);
    auto* turningItem = new QTableWidgetItem(turning);
    turningItem->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
    table_->setItem(i, TurningColumn, turningItem);
  }
  colorByBac_->setChecked(document_->toolSettings().colorLinesByBac);
  measurements_->setEnabled(!features.empty() && document_->fieldsReady());
  if (selected >= 0 && selected < table_->rowCount()) table_->selectRow(selected);
  region_->setEnabled(!document_->selectedRegion().empty());
  refreshing_ = false;
}

}  // namespace meshwire::ui
