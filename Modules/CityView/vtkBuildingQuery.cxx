// SPDX-License-Identifier: BSD-3-Clause
#include "vtkBuildingQuery.h"

#include "CityViewJson.h"

#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <set>

vtkStandardNewMacro(vtkBuildingQuery);

namespace
{
bool Number(const std::string& text, double& value)
{
  if (text.empty())
    return false;
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return end && *end == '\0' && std::isfinite(value) &&
    !std::isspace(static_cast<unsigned char>(text[0]));
}

std::string Trim(const std::string& s)
{
  const std::size_t a = s.find_first_not_of(" \t\r\n");
  if (a == std::string::npos)
    return std::string();
  return s.substr(a, s.find_last_not_of(" \t\r\n") - a + 1);
}

bool SameName(const std::string& a, const std::string& b)
{
  return a.size() == b.size() &&
    std::equal(a.begin(), a.end(), b.begin(),
      [](unsigned char x, unsigned char y) { return std::tolower(x) == std::tolower(y); });
}

// "a, b, c" of at most `most` names, "..." after: enough to correct a typo on one line.
std::string Some(const std::set<std::string>& names, std::size_t most = 12)
{
  std::string out;
  std::size_t n = 0;
  for (const std::string& s : names)
  {
    if (n++ == most)
      return out + ", ...";
    out += (out.empty() ? "" : ", ") + s;
  }
  return out.empty() ? "none" : out;
}
}

bool vtkBuildingQuery::SetQuery(const std::string& text, std::string& error)
{
  const std::size_t at = text.find_first_of("=<>");
  const std::string name = at == std::string::npos ? std::string() : Trim(text.substr(0, at));
  const std::string value = at == std::string::npos ? std::string() : Trim(text.substr(at + 1));
  if (name.empty() || value.empty())
  {
    error = "needs NAME=VALUE, NAME>NUMBER or NAME<NUMBER, not '" + urbanlens::OneLine(text) + "'";
    return false;
  }
  const int op = text[at] == '=' ? Equal : text[at] == '>' ? Greater : Less;
  double number = 0;
  if (op != Equal && !Number(value, number))
  {
    error = std::string("'") + text[at] + "' compares numbers, not '" + urbanlens::OneLine(value) +
      "' (in '" + urbanlens::OneLine(text) + "')";
    return false;
  }
  this->AttributeName = name;
  this->AttributeValue = value;
  this->Operator = op;
  this->Modified();
  return true;
}

std::string vtkBuildingQuery::GetQuery() const
{
  const char op = this->Operator == Equal ? '=' : this->Operator == Greater ? '>' : '<';
  return this->AttributeName + op + this->AttributeValue;
}

bool vtkBuildingQuery::Match(
  vtkFieldData* fd, int numberOfBuildings, std::vector<int>& buildings, std::string& error) const
{
  buildings.clear();
  if (this->AttributeName.empty())
  {
    error = "no query set";
    return false;
  }
  auto* index =
    fd ? vtkIntArray::SafeDownCast(fd->GetAbstractArray("BuildingAttributeIndex")) : nullptr;
  auto* names =
    fd ? vtkStringArray::SafeDownCast(fd->GetAbstractArray("BuildingAttributeName")) : nullptr;
  auto* values =
    fd ? vtkStringArray::SafeDownCast(fd->GetAbstractArray("BuildingAttributeValue")) : nullptr;
  const vtkIdType rows = index && names && values
    ? std::min(
        { index->GetNumberOfTuples(), names->GetNumberOfValues(), values->GetNumberOfValues() })
    : 0;
  double wanted = 0;
  const bool numeric = Number(this->AttributeValue, wanted);
  std::vector<char> match(static_cast<std::size_t>(std::max(numberOfBuildings, 0)), 0);
  std::set<std::string> otherNames, seenValues;
  bool present = false;
  for (vtkIdType i = 0; i < rows; ++i)
  {
    const int b = index->GetValue(i);
    if (b < 0 || b >= numberOfBuildings)
      continue;
    const std::string& name = names->GetValue(i);
    if (!SameName(name, this->AttributeName))
    {
      otherNames.insert(name);
      continue;
    }
    present = true;
    const std::string& v = values->GetValue(i);
    seenValues.insert(v);
    double x = 0;
    const bool isNumber = Number(v, x);
    bool hit = false;
    switch (this->Operator)
    {
      case Greater:
        hit = isNumber && x > wanted;
        break;
      case Less:
        hit = isNumber && x < wanted;
        break;
      default:
        hit = numeric && isNumber ? x == wanted : v == this->AttributeValue;
    }
    if (hit)
      match[b] = 1;
  }
  if (!present)
  {
    // The query's text and the file's names and values: any byte may be in them.
    error = urbanlens::OneLine("no building has the attribute '" + this->AttributeName +
      "' (attributes there are: " + Some(otherNames) + ")");
    return false;
  }
  for (int b = 0; b < numberOfBuildings; ++b)
    if (match[b])
      buildings.push_back(b);
  if (buildings.empty())
  {
    error = urbanlens::OneLine("no building matches '" + this->GetQuery() + "' (values of " +
      this->AttributeName + " there are: " + Some(seenValues) + ")");
    return false;
  }
  return true;
}

void vtkBuildingQuery::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "AttributeName: " << this->AttributeName << "\n";
  os << indent << "AttributeValue: " << this->AttributeValue << "\n";
  os << indent << "Operator: "
     << (this->Operator == Equal        ? "="
            : this->Operator == Greater ? ">"
                                        : "<")
     << "\n";
}
