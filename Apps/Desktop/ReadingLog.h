// SPDX-License-Identifier: BSD-3-Clause
// What reading a file left out, in the window that shows it (issue 27): the
// count in the status bar, as a message and as a permanent button that
// stays until the next file, and the list one click away (the button, or
// View > Reading messages), one line a message. The panorama window and the
// city window share it.
#ifndef ReadingLog_h
#define ReadingLog_h

#include <QObject>
#include <QPointer>
#include <QStringList>

class QAction;
class QDialog;
class QMainWindow;
class QToolButton;

class ReadingLog : public QObject
{
  Q_OBJECT
public:
  /** Adds the count's button to `window`'s status bar (hidden while there is nothing to say). */
  explicit ReadingLog(QMainWindow* window);

  /**
   * The warnings and errors of reading `file` (now shown), replacing the last
   * file's: the status bar says how many (and the first), the list follows.
   */
  void Set(const QString& file, const QStringList& messages);
  const QStringList& GetMessages() const { return this->Messages; }
  /** "Reading messages" for the View menu: opens the list, as the button does. */
  QAction* GetAction() { return this->Action; }
  /** Opens the list (not modal; the same dialog again while it is open). */
  void Show();
  /** The status bar's line: "N warning(s) while reading (View > Reading messages): first". */
  static QString Summary(const QStringList& messages);

private:
  void Fill();

  QMainWindow* Window;
  QString File;
  QStringList Messages;
  QAction* Action;
  QToolButton* Count;
  QPointer<QDialog> List;
};

#endif
