// The features panel: the extracted feature lines (paper Sec. 4) with name, colour, open or
// closed, length and visibility; rename, recolour, hide, delete, export the selected region.
#pragma once

#include <QWidget>

#include "ui/document/document.h"

class QPushButton;
class QTableWidget;

namespace meshwire::ui {

class FeaturesPanel : public QWidget {
  Q_OBJECT

 public:
  enum Column { NameColumn, ColorColumn, KindColumn, SeedsColumn, LengthColumn, ColumnCount };

  explicit FeaturesPanel(Document* document, QWidget* parent = nullptr);

  // Rebuilds the rows from the document (cheap: features are few).
  void refresh();
  QTableWidget* table() const { return table_; }
  int selectedFeature() const;

 signals:
  void exportRegionRequested();

 private:
  Document* document_;
  QTableWidget* table_;
  QPushButton* delete_;
  QPushButton* reroute_;
  QPushButton* rerouteAll_;
  QPushButton* region_;
  bool refreshing_ = false;
};

}  // namespace meshwire::ui
