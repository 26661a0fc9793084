// SPDX-License-Identifier: BSD-3-Clause
#include "IdentifyPanel.h"

#include <QHeaderView>

IdentifyPanel::IdentifyPanel(QWidget* parent)
  : QTreeWidget(parent)
{
  this->setColumnCount(2);
  this->setHeaderLabels({ "property", "value" });
  this->setRootIsDecorated(true);
  this->header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
  this->ClearSurface();
}

void IdentifyPanel::ClearSurface()
{
  this->clear();
  new QTreeWidgetItem(this, QStringList{ "click a surface", "" });
}

void IdentifyPanel::ShowSurface(const vtkCityObjectInfo::Surface& s,
  const std::vector<std::pair<std::string, std::string>>& attributes, const QString& position)
{
  this->clear();
  auto row = [this](QTreeWidgetItem* parent, const QString& key, const QString& value) {
    auto* item = parent ? new QTreeWidgetItem(parent, QStringList{ key, value })
                        : new QTreeWidgetItem(this, QStringList{ key, value });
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
}

QString IdentifyPanel::ValueOf(const QString& key) const
{
  const auto found = this->findItems(key, Qt::MatchExactly | Qt::MatchRecursive, 0);
  for (QTreeWidgetItem* item : found)
    if (item->parent()) // the leaves: the top rows only summarise
      return item->text(1);
  return QString();
}
