// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <QEvent>
#include <QHelpEvent>
#include <QLabel>
#include <QPainter>
#include <QToolTip>

/// The dock's status line: always one line. A longer text (a refusal, load
/// notes) is elided, with the whole text as its tooltip, instead of
/// wrapping: a second line moved the buttons and the histogram by a line's
/// height under the cursor.
class pqStatusLine : public QLabel
{
public:
  using QLabel::QLabel;

protected:
  void paintEvent(QPaintEvent*) override
  {
    QPainter painter(this);
    const QRect r = this->contentsRect();
    painter.setPen(this->palette().color(QPalette::WindowText));
    painter.drawText(r, Qt::AlignLeft | Qt::AlignVCenter,
      this->fontMetrics().elidedText(this->text(), Qt::ElideRight, r.width()));
  }
  bool event(QEvent* e) override
  {
    if (e->type() == QEvent::ToolTip && this->toolTip().isEmpty() &&
        this->fontMetrics().horizontalAdvance(this->text()) > this->contentsRect().width())
    {
      QToolTip::showText(static_cast<QHelpEvent*>(e)->globalPos(), this->text(), this);
      return true;
    }
    return QLabel::event(e);
  }
};
