// SPDX-License-Identifier: BSD-3-Clause
// The status bar's readout label: text() keeps the whole readout and the
// tooltip shows it, while the label draws it elided in the middle where it
// is wider than the label, so that both the façade number and position at
// its start and the surface id and value at its end stay readable (a label
// cut at one side loses a long gml:id's distinguishing end or the start).
#ifndef ReadoutLabel_h
#define ReadoutLabel_h

#include <QEvent>
#include <QFontMetrics>
#include <QLabel>
#include <QPainter>
#include <QStyle>

class ReadoutLabel : public QLabel
{
public:
  explicit ReadoutLabel(QWidget* parent = nullptr)
    : QLabel(parent)
  {}

  /** What is drawn: text() elided in the middle to the label's width. */
  QString GetShownText() const
  {
    return this->fontMetrics().elidedText(
      this->text(), Qt::ElideMiddle, this->contentsRect().width());
  }

  /** The same whatever the text: a new readout never asks for a new layout. */
  QSize sizeHint() const override { return QSize(620, this->QLabel::minimumSizeHint().height()); }

  /** Any width: the text is elided to it, never widens the status bar. */
  QSize minimumSizeHint() const override
  {
    return QSize(
      8 * this->fontMetrics().averageCharWidth(), this->QLabel::minimumSizeHint().height());
  }

protected:
  // The tooltip is the whole text as it is when asked for (set however it was: setText, clear).
  bool event(QEvent* e) override
  {
    if (e->type() == QEvent::ToolTip)
      this->setToolTip(this->text());
    return this->QLabel::event(e);
  }

  void paintEvent(QPaintEvent*) override
  {
    QPainter painter(this);
    this->style()->drawItemText(&painter, this->contentsRect(), static_cast<int>(this->alignment()),
      this->palette(), this->isEnabled(), this->GetShownText(), this->foregroundRole());
  }
};

#endif
