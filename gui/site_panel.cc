#include "gui/site_panel.h"

#include <QAction>
#include <QHBoxLayout>
#include <QInputDialog>
#include <QListWidget>
#include <QPushButton>
#include <QVBoxLayout>

namespace classmate::gui {

namespace {
constexpr int kKindRole = Qt::UserRole;
constexpr int kIndexRole = Qt::UserRole + 1;
}  // namespace

SitePanel::SitePanel(SiteDocument* document, QWidget* parent) : QWidget(parent), document_(document) {
  auto* layout = new QVBoxLayout(this);
  list_ = new QListWidget(this);
  list_->setObjectName("site_list");
  layout->addWidget(list_, 1);
  auto* buttons = new QHBoxLayout;
  go_ = new QPushButton(tr("Go to"), this);
  go_->setToolTip(tr("Send the robot to the place selected"));
  rename_ = new QPushButton(tr("Rename"), this);
  remove_ = new QPushButton(tr("Delete"), this);
  remove_->setToolTip(tr("Delete the place or zone selected (Del)"));
  speed_ = new QPushButton(tr("Speed…"), this);
  speed_->setToolTip(tr("How fast the robot may drive in the slow zone selected"));
  for (QPushButton* b : {go_, rename_, remove_, speed_}) buttons->addWidget(b);
  layout->addLayout(buttons);

  auto* del = new QAction(this);
  del->setShortcut(QKeySequence::Delete);
  del->setShortcutContext(Qt::WidgetWithChildrenShortcut);
  connect(del, &QAction::triggered, this, &SitePanel::RemoveSelected);
  addAction(del);

  connect(go_, &QPushButton::clicked, this, &SitePanel::GoToSelected);
  connect(remove_, &QPushButton::clicked, this, &SitePanel::RemoveSelected);
  connect(rename_, &QPushButton::clicked, this, [this] {
    const SiteItem item = selected();
    if (!item.valid()) return;
    bool ok = false;
    const QString name = QInputDialog::getText(this, tr("Rename"), tr("New name:"), QLineEdit::Normal,
                                               document_->NameOf(item), &ok);
    if (ok) {
      if (const QString error = document_->Rename(item, name); !error.isEmpty()) emit problem(error);
    }
  });
  connect(speed_, &QPushButton::clicked, this, [this] {
    const SiteItem item = selected();
    if (item.kind != SiteItem::Kind::kSpeed || !item.valid()) return;
    bool ok = false;
    const double v = QInputDialog::getDouble(this, tr("Slow zone"), tr("Top speed in the zone (m/s):"),
                                             document_->site().zones.speed[item.index].max_speed, 0.05, 1.0, 2, &ok);
    if (ok) {
      if (const QString error = document_->SetSpeedLimit(item, v); !error.isEmpty()) emit problem(error);
    }
  });
  connect(list_, &QListWidget::itemDoubleClicked, this, [this] { GoToSelected(); });
  connect(list_, &QListWidget::currentRowChanged, this, &SitePanel::UpdateButtons);
  connect(document_, &SiteDocument::changed, this, &SitePanel::Refill);
  Refill();
}

QString SitePanel::Describe(const SiteItem& item) const {
  const QString name = document_->NameOf(item);
  switch (item.kind) {
    case SiteItem::Kind::kPlace: return tr("Place: %1").arg(name);
    case SiteItem::Kind::kNoGo: return tr("No-go: %1").arg(name);
    case SiteItem::Kind::kSpeed:
      return tr("Slow (%1 m/s): %2").arg(document_->site().zones.speed[item.index].max_speed, 0, 'f', 2).arg(name);
    case SiteItem::Kind::kWall: return tr("Wall: %1").arg(name);
  }
  return name;
}

void SitePanel::Refill() {
  const SiteItem keep = selected();
  list_->clear();
  for (const SiteItem& item : document_->Items()) {
    auto* row = new QListWidgetItem(Describe(item), list_);
    row->setData(kKindRole, static_cast<int>(item.kind));
    row->setData(kIndexRole, item.index);
  }
  Select(keep);
  UpdateButtons();
}

SiteItem SitePanel::selected() const {
  const QListWidgetItem* row = list_->currentItem();
  if (row == nullptr) return {};
  return {static_cast<SiteItem::Kind>(row->data(kKindRole).toInt()), row->data(kIndexRole).toInt()};
}

void SitePanel::Select(const SiteItem& item) {
  for (int i = 0; i < list_->count(); ++i) {
    const QListWidgetItem* row = list_->item(i);
    if (row->data(kKindRole).toInt() == static_cast<int>(item.kind) && row->data(kIndexRole).toInt() == item.index) {
      list_->setCurrentRow(i);
      return;
    }
  }
}

void SitePanel::UpdateButtons() {
  const SiteItem item = selected();
  go_->setEnabled(item.valid() && item.kind == SiteItem::Kind::kPlace);
  rename_->setEnabled(item.valid());
  remove_->setEnabled(item.valid());
  speed_->setEnabled(item.valid() && item.kind == SiteItem::Kind::kSpeed);
}

void SitePanel::GoToSelected() {
  const SiteItem item = selected();
  if (!item.valid() || item.kind != SiteItem::Kind::kPlace) return;
  const nav::Place& place = document_->site().places[item.index];
  emit goToRequested(place.pose.x, place.pose.y, place.pose.theta, QString::fromStdString(place.name));
}

void SitePanel::RemoveSelected() {
  const SiteItem item = selected();
  if (!item.valid()) return;
  if (const QString error = document_->Remove(item); !error.isEmpty()) emit problem(error);
}

}  // namespace classmate::gui
