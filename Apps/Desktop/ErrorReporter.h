// SPDX-License-Identifier: BSD-3-Clause
// Errors the user must see: a message box over the window plus the status
// bar's message area. The box is opened window-modal without blocking (a
// nested event loop would stall scripted runs and tests); Reported() lets a
// test observe what was shown.
#ifndef ErrorReporter_h
#define ErrorReporter_h

#include <QObject>
#include <QString>

class QMainWindow;

class ErrorReporter : public QObject
{
  Q_OBJECT
public:
  explicit ErrorReporter(QMainWindow* window);

  /** Shows `message` (one line, naming the file and what is wrong). */
  void Report(const QString& message);

  const QString& GetLastMessage() const { return this->LastMessage; }
  int GetNumberOfReports() const { return this->Count; }

signals:
  void Reported(const QString& message);

private:
  QMainWindow* Window;
  QString LastMessage;
  int Count = 0;
};

#endif
