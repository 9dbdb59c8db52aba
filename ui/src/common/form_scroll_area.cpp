#include "rinscal/ui/common/form_scroll_area.h"

#include <QScrollBar>

namespace rinscal::ui {

QScrollArea* formScrollArea(QWidget* content, QWidget* parent) {
  auto* scroll = new QScrollArea(parent);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  scroll->setMinimumWidth(content->minimumSizeHint().width() +
                          scroll->verticalScrollBar()->sizeHint().width() + 4);
  scroll->setWidget(content);
  return scroll;
}

}  // namespace rinscal::ui
