// The features panel: the extracted feature lines (paper Sec. 4) with name, colour, open or
// closed, length, mean BAC and turning along it, and visibility; rename, recolour, hide,
// delete, re-route, export the measurement CSV or the selected region, colour lines by BAC.
#pragma once

#include <QWidget>

#include "ui/document/document.h"

class QCheckBox;
class QPushButton;
class QTableWidget;

namespace meshwire::ui {

class FeaturesPanel : public QWidget {
  Q_OBJECT

 public:
  enum Column {
    NameColumn,
    ColorColumn,
    KindColumn,
    SeedsColumn,
    LengthColumn,
    BacColumn,
    TurningColumn,
    ColumnCount
  };

  explicit FeaturesPanel(Document* document, QWidget* parent = nullptr);

  // Rebuilds the rows from the document (cheap: features are few).
  void refresh();
  QTableWidget* table() const { return table_; }
  int selectedFeature() const;

 signals:
  void exportRegionRequested();
  // The user asked for the measurement CSV of the selected feature (-1: every feature).
  void exportMeasurementsRequested(int feature);

 private:
  Document* document_;
  QTableWidget* table_;
  QPushButton* delete_;
  QPushButton* reroute_;
  QPushButton* rerouteAll_;
  QPushButton* region_;
  QPushButton* measurements_;
  QCheckBox* colorByBac_;
  bool refreshing_ = false;
};

}  // namespace meshwire::ui
