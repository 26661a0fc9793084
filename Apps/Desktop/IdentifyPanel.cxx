// SPDX-License-Identifier: BSD-3-Clause
#include "IdentifyPanel.h"

#include <QHeaderView>

IdentifyPanel::IdentifyPanel(QWidget* parent)
  : QTreeWidget(parent)
{
  this->setColumnCount(2);
  this->setHeaderLabels({ "property", "value" });
  this->setRootIsDecorated(true);
  // Ids differ at their ends (a building's surfaces share its prefix): a
  // long value keeps both, its tooltip the whole text. The property column
  // is the user's to resize; until he does, it fits its names up to 40 %
  // of the panel, so that an attribute's long name cannot squeeze the values.
  this->setTextElideMode(Qt::ElideMiddle);
  this->header()->setSectionResizeMode(0, QHeaderView::Interactive);
  this->header()->setStretchLastSection(true);
  connect(this->header(), &QHeaderView::sectionResized, this, [this](int section, int, int) {
    if (section == 0 && !this->Fitting)
      this->UserWidth = true;
  });
  this->ClearSurface();
}

void IdentifyPanel::FitPropertyColumn()
{
  if (this->UserWidth)
    return;
  this->Fitting = true;
  this->resizeColumnToContents(0);
  const int most = static_cast<int>(0.4 * this->viewport()->width());
  if (most > 0 && this->columnWidth(0) > most)
    this->setColumnWidth(0, most);
  this->Fitting = false;
}

void IdentifyPanel::ClearSurface()
{
  this->clear();
  auto* hint = new QTreeWidgetItem(this, QStringList{ "click a surface", "" });
  hint->setToolTip(0, hint->text(0));
}

void IdentifyPanel::ShowSurface(const vtkCityObjectInfo::Surface& s,
  const std::vector<std::pair<std::string, std::string>>& attributes, const QString& position)
{
  this->clear();
  auto row = [this](QTreeWidgetItem* parent, const QString& key, const QString& value) {
    auto* item = parent ? new QTreeWidgetItem(parent, QStringList{ key, value })
                        : new QTreeWidgetItem(this, QStringList{ key, value });
    item->setToolTip(0, key);
    item->setToolTip(1, value);
    return item;
  };
  auto* surface = row(nullptr, "surface", QString::fromStdString(s.Type));
  row(surface, "gml:id", QString::fromStdString(s.GmlId.empty() ? s.Id : s.GmlId));
  row(surface, "type", QString::fromStdString(s.Type));
  row(surface, "area (m²)", QString::number(s.Area, 'f', 2));
  row(surface, "azimuth (°)", QString::number(s.Azimuth, 'f', 1));
  row(surface, "tilt (°)", QString::number(s.Tilt, 'f', 1));
  row(surface, "polygons", QString::number(s.Polygons));
  row(surface, "clicked at", position);
  auto* building = row(nullptr, "building", QString::fromStdString(s.BuildingId));
  row(building, "building", QString::fromStdString(s.BuildingId));
  row(building, "part", QString::fromStdString(s.PartId.empty() ? "(none)" : s.PartId));
  auto* attrs = row(nullptr, "attributes", QString::number(attributes.size()));
  for (const auto& a : attributes)
    row(attrs, QString::fromStdString(a.first), QString::fromStdString(a.second));
  this->expandAll();
  this->FitPropertyColumn();
}

QString IdentifyPanel::ValueOf(const QString& key) const
{
  const auto found = this->findItems(key, Qt::MatchExactly | Qt::MatchRecursive, 0);
  for (QTreeWidgetItem* item : found)
    if (item->parent()) // the leaves: the top rows only summarise
      return item->text(1);
  return QString();
}
