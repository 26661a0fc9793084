// SPDX-License-Identifier: BSD-3-Clause
// A command's progress on stderr, fed by the modules' ProgressEvents
// (UpdateProgress) and by batch steps: a bar with count and ETA when stderr
// is a terminal, one JSON object a line with --progress json, else nothing.
#ifndef Progress_h
#define Progress_h

#include <chrono>
#include <string>

class vtkObject;

class Progress
{
public:
  enum Mode
  {
    None,
    Bar,
    Json
  };

  /** auto (a bar when stderr is a terminal), bar, json or none; false for anything else. */
  static bool ParseMode(const std::string& text, Mode& mode);

  explicit Progress(Mode mode = None);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  /** Reports `object`'s ProgressEvents (a fraction 0..1) as stage `stage`. */
  void Watch(vtkObject* object, const std::string& stage);

  /** A batch step: `done` of `total` items finished, the last one `item`. */
  void Step(
    const std::string& stage, long done, long total, const std::string& item = std::string());

  /** Reports a fraction of `stage` (what Watch's observers call). */
  void Fraction(const std::string& stage, double fraction);

  /** Ends the bar's line so that messages after it start on their own. */
  void EndLine();

private:
  using Clock = std::chrono::steady_clock;
  void Report(
    const std::string& stage, double fraction, long done, long total, const std::string& item);

  Mode Output;
  std::string Stage;
  Clock::time_point StageStart, LastShown;
  double LastFraction = -1.0;
  bool OnLine = false; // the bar's line is open
};

#endif
