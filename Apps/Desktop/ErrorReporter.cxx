// SPDX-License-Identifier: BSD-3-Clause
#include "ErrorReporter.h"

#include <QMainWindow>
#include <QMessageBox>
#include <QStatusBar>

ErrorReporter::ErrorReporter(QMainWindow* window)
  : QObject(window)
  , Window(window)
{}

void ErrorReporter::Report(const QString& message)
{
  this->LastMessage = message;
  ++this->Count;
  // No timeout: an error stays in the message area until the next message.
  this->Window->statusBar()->showMessage(message);
  auto* box =
    new QMessageBox(QMessageBox::Warning, "UrbanLens", message, QMessageBox::Ok, this->Window);
  box->setObjectName("UrbanLensError");
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
  emit this->Reported(message);
}
