// SPDX-License-Identifier: BSD-3-Clause
#include "ReadingLog.h"

#include <QAction>
#include <QDialog>
#include <QDialogButtonBox>
#include <QFileInfo>
#include <QLabel>
#include <QListWidget>
#include <QMainWindow>
#include <QStatusBar>
#include <QStyle>
#include <QToolButton>
#include <QVBoxLayout>

ReadingLog::ReadingLog(QMainWindow* window)
  : QObject(window)
  , Window(window)
{
  this->Action = new QAction("Reading &messages", window);
  this->Action->setObjectName("ReadingMessagesAction");
  this->Action->setToolTip("The warnings of reading the file shown, one a line");
  connect(this->Action, &QAction::triggered, this, &ReadingLog::Show);
  this->Count = new QToolButton(window->statusBar());
  this->Count->setObjectName("ReadingMessagesButton");
  this->Count->setAutoRaise(true);
  this->Count->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  this->Count->setIcon(window->style()->standardIcon(QStyle::SP_MessageBoxWarning));
  this->Count->setVisible(false);
  connect(this->Count, &QToolButton::clicked, this, &ReadingLog::Show);
  window->statusBar()->addPermanentWidget(this->Count);
}

QString ReadingLog::Summary(const QStringList& messages)
{
  if (messages.isEmpty())
    return QString();
  return QString("%1 warning(s) while reading (View > Reading messages): %2")
    .arg(messages.size())
    .arg(messages.front());
}

void ReadingLog::Set(const QString& file, const QStringList& messages)
{
  this->File = file;
  this->Messages = messages;
  this->Count->setVisible(!messages.isEmpty());
  this->Count->setText(QString("%1 warning(s) while reading").arg(messages.size()));
  this->Count->setToolTip(
    messages.isEmpty() ? QString() : "Click for the list. The first: " + messages.front());
  if (!messages.isEmpty())
    this->Window->statusBar()->showMessage(Summary(messages));
  if (this->List)
    this->Fill();
}

void ReadingLog::Show()
{
  if (!this->List)
  {
    auto* dialog = new QDialog(this->Window);
    dialog->setObjectName("ReadingMessagesDialog");
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    auto* layout = new QVBoxLayout(dialog);
    auto* title = new QLabel(dialog);
    title->setObjectName("ReadingMessagesTitle");
    title->setWordWrap(true);
    layout->addWidget(title);
    auto* list = new QListWidget(dialog);
    list->setObjectName("ReadingMessagesList");
    list->setWordWrap(true);
    list->setSelectionMode(QAbstractItemView::ExtendedSelection); // Ctrl+C copies lines
    layout->addWidget(list);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, dialog);
    connect(buttons, &QDialogButtonBox::rejected, dialog, &QDialog::close);
    layout->addWidget(buttons);
    dialog->resize(760, 360);
    this->List = dialog;
    this->Fill();
  }
  this->List->show();
  this->List->raise();
}

void ReadingLog::Fill()
{
  const QString name = QFileInfo(this->File).fileName();
  this->List->setWindowTitle("Reading messages - " + name);
  auto* title = this->List->findChild<QLabel*>("ReadingMessagesTitle");
  title->setText(this->File.isEmpty() ? QString("No file is open.")
      : this->Messages.isEmpty()
      ? QString("No warnings while reading %1.").arg(this->File)
      : QString("%1 warning(s) while reading %2:").arg(this->Messages.size()).arg(this->File));
  auto* list = this->List->findChild<QListWidget*>("ReadingMessagesList");
  list->clear();
  list->addItems(this->Messages);
}
