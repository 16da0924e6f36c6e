#include "ui/panels/features_panel.h"

#include <QColorDialog>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

namespace meshwire::ui {

FeaturesPanel::FeaturesPanel(Document* document, QWidget* parent)
    : QWidget(parent), document_(document) {
  table_ = new QTableWidget(0, ColumnCount);
  table_->setHorizontalHeaderLabels({tr("Name"), tr(""), tr("Kind"), tr("Seeds"), tr("Length")});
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
  region_ = new QPushButton(tr("Export region..."));
  region_->setToolTip(tr("Alt+click inside a closed feature selects its region"));
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(delete_);
  buttons->addWidget(reroute_);
  buttons->addWidget(rerouteAll_);
  buttons->addWidget(region_);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(table_);
  layout->addLayout(buttons);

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
  }
  if (selected >= 0 && selected < table_->rowCount()) table_->selectRow(selected);
  region_->setEnabled(!document_->selectedRegion().empty());
  refreshing_ = false;
}

}  // namespace meshwire::ui
