// SPDX-License-Identifier: BSD-3-Clause
#include "MCOPLayout.h"

#include <algorithm>
#include <cmath>

namespace urbanlens
{
std::vector<LayoutRow> WrapRows(const std::vector<LayoutItem>& items, double limit)
{
  std::vector<LayoutRow> rows;
  for (std::size_t i = 0; i < items.size(); ++i)
  {
    const LayoutItem& item = items[i];
    const bool fresh = rows.empty() || rows.back().Ring != item.Ring ||
      rows.back().Width + item.Width > limit * (1 + 1e-12);
    if (fresh)
    {
      LayoutRow row;
      row.Ring = item.Ring;
      row.First = static_cast<int>(i);
      rows.push_back(row);
    }
    rows.back().Last = static_cast<int>(i);
    rows.back().Width += item.Width;
  }
  return rows;
}

double ChooseRowLimit(
  const std::vector<LayoutItem>& items, double height, double gap, double aspect)
{
  double total = 0, widest = 0;
  for (const LayoutItem& item : items)
  {
    total += item.Width;
    widest = std::max(widest, item.Width);
  }
  auto shape = [&](double limit) {
    const std::vector<LayoutRow> rows = WrapRows(items, limit);
    double width = 0;
    for (const LayoutRow& row : rows)
      width = std::max(width, row.Width);
    const double h = rows.size() * height + (rows.size() - 1) * gap;
    return std::fabs(std::log(std::max(width, 1e-9) / std::max(h, 1e-9) / aspect));
  };
  // Candidates: for k rows the narrowest limit that still gives k rows of
  // the longest ring (bisection: the row count only falls as the limit grows).
  double best = total, bestScore = shape(total);
  const int most = static_cast<int>(std::min<std::size_t>(items.size(), 256));
  for (int k = 2; k <= most; ++k)
  {
    double lo = std::max(widest, total / k) * (1 - 1e-9), hi = total;
    for (int step = 0; step < 50; ++step)
    {
      const double mid = 0.5 * (lo + hi);
      int rowsOfRing0 = 0;
      for (const LayoutRow& row : WrapRows(items, mid))
        rowsOfRing0 += row.Ring == items.front().Ring;
      (rowsOfRing0 <= k ? hi : lo) = mid;
    }
    const double score = shape(hi);
    if (score < bestScore - 1e-12)
    {
      best = hi;
      bestScore = score;
    }
    if (hi <= widest * (1 + 1e-9))
      break; // one camera a row: no narrower limit changes anything
  }
  return best;
}
}
