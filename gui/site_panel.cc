#include "gui/site_panel.h"

#include <QAbstractItemView>
#include <QAction>
#include <QHBoxLayout>
#include <QInputDialog>
#include <QListWidget>
#include <QPushButton>
#include <QVBoxLayout>

#include <algorithm>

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
  auto* tours = new QHBoxLayout;
  route_ = new QPushButton(tr("Route"), this);
  route_->setToolTip(tr("Visit the places selected (Ctrl+click them in order), once"));
  patrol_ = new QPushButton(tr("Patrol"), this);
  patrol_->setToolTip(tr("Go round the places selected (Ctrl+click them in order) until cancelled"));
  tours->addWidget(route_);
  tours->addWidget(patrol_);
  layout->addLayout(tours);
  list_->setSelectionMode(QAbstractItemView::ExtendedSelection);
  connect(route_, &QPushButton::clicked, this, [this] { StartTour(false); });
  connect(patrol_, &QPushButton::clicked, this, [this] { StartTour(true); });
  connect(list_, &QListWidget::itemSelectionChanged, this, [this] {
    // Keep the order of selection: places that stay keep their turn, new ones come last.
    std::vector<int> now;
    for (const QListWidgetItem* row : list_->selectedItems()) {
      if (static_cast<SiteItem::Kind>(row->data(kKindRole).toInt()) == SiteItem::Kind::kPlace) {
        now.push_back(row->data(kIndexRole).toInt());
      }
    }
    std::vector<int> order;
    for (int i : selection_order_) {
      if (std::find(now.begin(), now.end(), i) != now.end()) order.push_back(i);
    }
    for (int i : now) {
      if (std::find(order.begin(), order.end(), i) == order.end()) order.push_back(i);
    }
    selection_order_ = order;
    UpdateButtons();
  });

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
  selection_order_.clear();  // indices may have moved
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
  route_->setEnabled(selection_order_.size() >= 2);
  patrol_->setEnabled(selection_order_.size() >= 2);
}

std::vector<int> SitePanel::selectedPlaces() const { return selection_order_; }

bool SitePanel::StartTour(bool patrol) {
  if (selection_order_.size() < 2) return false;
  nav::Mission mission;
  mission.kind = patrol ? nav::Mission::Kind::kPatrol : nav::Mission::Kind::kRoute;
  for (int i : selection_order_) {
    const nav::Place& place = document_->site().places[i];
    mission.goals.push_back({place.pose, place.name, 0.10, 10.0});
  }
  emit missionRequested(mission);
  return true;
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
