// SPDX-License-Identifier: BSD-3-Clause
// The Identify panel: what is known of the surface last clicked (ids, type,
// building and part, area, orientation, the building's CityGML attributes,
// where it was clicked). Display only: vtkCityObjectInfo computes it.
#ifndef IdentifyPanel_h
#define IdentifyPanel_h

#include "vtkCityObjectInfo.h"

#include <QTreeWidget>

#include <string>
#include <utility>
#include <vector>

class IdentifyPanel : public QTreeWidget
{
  Q_OBJECT
public:
  explicit IdentifyPanel(QWidget* parent = nullptr);

  void ShowSurface(const vtkCityObjectInfo::Surface& surface,
    const std::vector<std::pair<std::string, std::string>>& attributes, const QString& position);
  void ClearSurface();

  /** The value shown for `key` ("gml:id", "area (m²)", an attribute name, ...); empty where none.
   */
  QString ValueOf(const QString& key) const;

private:
  void FitPropertyColumn();
  bool UserWidth = false; // the user has resized the property column: his width stays
  bool Fitting = false;
};

#endif
