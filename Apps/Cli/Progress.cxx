// SPDX-License-Identifier: BSD-3-Clause
#include "Progress.h"

#include "UrbanLensJson.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkObject.h"

#include <json/json.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <unistd.h>

namespace
{
struct Watched
{
  Progress* Owner;
  std::string Stage;
};

void OnProgress(vtkObject*, unsigned long, void* clientData, void* callData)
{
  auto* watched = static_cast<Watched*>(clientData);
  if (callData)
    watched->Owner->Fraction(watched->Stage, *static_cast<double*>(callData));
}

void FreeWatched(void* clientData)
{
  delete static_cast<Watched*>(clientData);
}

std::string MinutesSeconds(double seconds)
{
  const long s = static_cast<long>(std::lround(seconds));
  char text[32];
  std::snprintf(text, sizeof(text), "%ld:%02ld", s / 60, s % 60);
  return text;
}
}

bool Progress::ParseMode(const std::string& text, Mode& mode)
{
  if (text == "auto" || text.empty())
    mode = ::isatty(STDERR_FILENO) ? Bar : None;
  else if (text == "bar")
    mode = Bar;
  else if (text == "json")
    mode = Json;
  else if (text == "none")
    mode = None;
  else
    return false;
  return true;
}

Progress::Progress(Mode mode)
  : Output(mode)
{}

Progress::~Progress()
{
  this->EndLine();
}

void Progress::Watch(vtkObject* object, const std::string& stage)
{
  if (this->Output == None || !object)
    return;
  vtkNew<vtkCallbackCommand> callback;
  callback->SetCallback(&OnProgress);
  callback->SetClientData(new Watched{ this, stage });
  callback->SetClientDataDeleteCallback(&FreeWatched);
  object->AddObserver(vtkCommand::ProgressEvent, callback);
}

void Progress::Fraction(const std::string& stage, double fraction)
{
  this->Report(stage, fraction, -1, -1, std::string());
}

void Progress::Step(const std::string& stage, long done, long total, const std::string& item)
{
  this->Report(stage, total > 0 ? static_cast<double>(done) / total : 1.0, done, total, item);
}

void Progress::EndLine()
{
  if (this->OnLine)
  {
    std::cerr << "\n" << std::flush;
    this->OnLine = false;
  }
}

void Progress::Report(
  const std::string& stage, double fraction, long done, long total, const std::string& item)
{
  if (this->Output == None || !std::isfinite(fraction))
    return;
  const Clock::time_point now = Clock::now();
  const bool newStage = stage != this->Stage;
  if (newStage)
  {
    this->EndLine();
    this->Stage = stage;
    this->StageStart = now;
    this->LastFraction = -1.0;
  }
  // Modules report often (the reader every 256 kB): a line per percent, a
  // redraw every 0.1 s, but every batch step and every stage's end.
  const bool step = total >= 0, end = fraction >= 1.0;
  const double sinceShown = std::chrono::duration<double>(now - this->LastShown).count();
  if (!newStage && !step && !end &&
    (this->Output == Json ? fraction - this->LastFraction < 0.01 : sinceShown < 0.1))
    return;
  if (!newStage && !step && fraction <= this->LastFraction)
    return;
  this->LastFraction = fraction;
  this->LastShown = now;
  const double elapsed = std::chrono::duration<double>(now - this->StageStart).count();
  const double eta = fraction > 0 ? elapsed * (1.0 - fraction) / fraction : NAN;
  if (this->Output == Json)
  {
    Json::Value line;
    line["stage"] = urbanlens::json::Text(stage);
    line["fraction"] = urbanlens::json::Number(fraction);
    if (step)
    {
      line["done"] = static_cast<Json::Int64>(done);
      line["total"] = static_cast<Json::Int64>(total);
    }
    if (!item.empty())
      line["item"] = urbanlens::json::Text(item);
    line["elapsed_s"] = urbanlens::json::Number(elapsed);
    line["eta_s"] = urbanlens::json::Number(eta);
    std::cerr << urbanlens::json::Compact(line) << "\n" << std::flush;
    return;
  }
  const int width = 30, filled = static_cast<int>(std::lround(std::min(1.0, fraction) * width));
  std::ostringstream bar;
  bar << "\r" << stage << " [" << std::string(filled, '#') << std::string(width - filled, '.')
      << "] " << static_cast<int>(std::lround(100 * std::min(1.0, fraction))) << "%";
  if (step)
    bar << " " << done << "/" << total;
  bar << " " << MinutesSeconds(elapsed);
  if (!end && std::isfinite(eta))
    bar << " ETA " << MinutesSeconds(eta);
  bar << "\033[K"; // clears what a longer line left
  std::cerr << bar.str() << std::flush;
  this->OnLine = true;
  if (end)
    this->EndLine();
}
