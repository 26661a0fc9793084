// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkBuildingQuery
 * @brief   Selects buildings by a CityGML attribute: NAME=VALUE, NAME>NUMBER, NAME<NUMBER (the
 * paper's "all hospitals" as foci).
 *
 * The attributes are the building readers' field arrays
 * BuildingAttributeIndex/Name/Value (function, usage, class, roofType,
 * measuredHeight, ..., and the generic attributes by their name), i.e. what
 * `urbanlens info --json` lists per building. The name is compared without
 * regard to case (as the landmark attribute); `=` compares numerically where
 * both the query's value and the building's parse as numbers (2100 matches
 * 2100.0), else as exact text; `>` and `<` need a number and skip values
 * that are not numbers. A building with the attribute more than once (its
 * BuildingParts' too) matches where any value does.
 */
#ifndef vtkBuildingQuery_h
#define vtkBuildingQuery_h

#include "UrbanLensCityViewModule.h"
#include "vtkObject.h"

#include <string>
#include <vector>

class vtkFieldData;

class URBANLENSCITYVIEW_EXPORT vtkBuildingQuery : public vtkObject
{
public:
  static vtkBuildingQuery* New();
  vtkTypeMacro(vtkBuildingQuery, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Operators
  {
    Equal = 0,
    Greater = 1,
    Less = 2
  };

  /**
   * Parses "NAME=VALUE", "NAME>NUMBER" or "NAME<NUMBER" (split at the first
   * of = > <). False, the query unchanged, with a one-line reason otherwise.
   */
  bool SetQuery(const std::string& text, std::string& error);
  /** The query as text, as SetQuery reads it. */
  std::string GetQuery() const;

  const std::string& GetAttributeName() const { return this->AttributeName; }
  const std::string& GetAttributeValue() const { return this->AttributeValue; }
  vtkGetMacro(Operator, int);

  /**
   * The BuildingIndex of every building in `numberOfBuildings` that matches,
   * ascending, from the reader's attribute field arrays in `fd`. False with a
   * one-line reason where no building has the attribute (naming the
   * attributes there are) or none matches (naming values there are).
   */
  bool Match(
    vtkFieldData* fd, int numberOfBuildings, std::vector<int>& buildings, std::string& error) const;

protected:
  vtkBuildingQuery() = default;
  ~vtkBuildingQuery() override = default;

private:
  vtkBuildingQuery(const vtkBuildingQuery&) = delete;
  void operator=(const vtkBuildingQuery&) = delete;

  std::string AttributeName;
  std::string AttributeValue;
  int Operator = Equal;
};

#endif
