#include "gui/responsiveness_probe.h"

#include <QVTKOpenGLNativeWidget.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>

#include <QApplication>
#include <QJsonArray>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

namespace classmate::gui {

namespace {

QJsonObject Summary(std::vector<double> v) {
  QJsonObject o;
  o["n"] = static_cast<double>(v.size());
  if (v.empty()) return o;
  std::sort(v.begin(), v.end());
  auto at = [&v](double q) {
    return v[std::min(v.size() - 1,
                      static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())) - 1))];
  };
  o["p50"] = at(0.50);
  o["p95"] = at(0.95);
  o["p99"] = at(0.99);
  o["max"] = v.back();
  return o;
}

}  // namespace

struct ResponsivenessProbe::Observers {
  struct Hook {
    ResponsivenessProbe* probe;
    int view;
  };
  std::vector<std::unique_ptr<Hook>> hooks;
  std::vector<std::pair<vtkRenderWindow*, unsigned long>> tags;
};

ResponsivenessProbe::ResponsivenessProbe(std::vector<QVTKOpenGLNativeWidget*> views,
                                         int input_period_ms, QObject* parent)
    : QObject(parent),
      input_view_(views.empty() ? nullptr : views.front()),
      views_(std::move(views)),
      input_period_ms_(input_period_ms),
      observers_(std::make_unique<Observers>()) {
  render_start_ns_.assign(views_.size(), -1);
  render_ms_.resize(views_.size());
  clock_.start();
  heartbeat_.setTimerType(Qt::PreciseTimer);
  heartbeat_.setInterval(10);
  connect(&heartbeat_, &QTimer::timeout, this, [this] {
    const qint64 now = clock_.nsecsElapsed();
    if (last_beat_ns_ > 0) late_ms_.push_back(std::max(0.0, (now - last_beat_ns_) / 1e6 - 10.0));
    last_beat_ns_ = now;
  });
  input_timer_.setInterval(input_period_ms_);
  connect(&input_timer_, &QTimer::timeout, this, &ResponsivenessProbe::PostInput);
  for (std::size_t i = 0; i < views_.size(); ++i) {
    vtkRenderWindow* window = views_[i]->renderWindow();
    auto hook = std::make_unique<Observers::Hook>(Observers::Hook{this, static_cast<int>(i)});
    for (const unsigned long event : {vtkCommand::StartEvent, vtkCommand::EndEvent}) {
      vtkNew<vtkCallbackCommand> cb;
      cb->SetClientData(hook.get());
      cb->SetCallback([](vtkObject*, unsigned long id, void* client, void*) {
        auto* h = static_cast<Observers::Hook*>(client);
        if (id == vtkCommand::StartEvent) h->probe->OnRenderStart(h->view);
        if (id == vtkCommand::EndEvent) h->probe->OnRenderEnd(h->view);
      });
      observers_->tags.emplace_back(window, window->AddObserver(event, cb));
    }
    observers_->hooks.push_back(std::move(hook));
  }
  if (input_view_) input_view_->installEventFilter(this);
}

ResponsivenessProbe::~ResponsivenessProbe() {
  for (const auto& [window, tag] : observers_->tags) window->RemoveObserver(tag);
}

void ResponsivenessProbe::Start() {
  running_ = true;
  last_beat_ns_ = 0;
  heartbeat_.start();
  if (input_period_ms_ > 0) input_timer_.start();
}

void ResponsivenessProbe::Stop() {
  running_ = false;
  heartbeat_.stop();
  input_timer_.stop();
}

void ResponsivenessProbe::PostInput() {
  QVTKOpenGLNativeWidget* view = input_view_;
  if (view == nullptr || posted_ns_ >= 0 || delivered_ns_ >= 0)
    return;  // the last one is still on its way
  const QPointF centre(view->width() / 2.0, view->height() / 2.0);
  wheel_sign_ = -wheel_sign_;  // in, out, in: the view stays where it was
  auto* wheel = new QWheelEvent(centre, view->mapToGlobal(centre.toPoint()), QPoint(),
                                QPoint(0, 120 * wheel_sign_), Qt::NoButton, Qt::NoModifier,
                                Qt::NoScrollPhase, false);
  posted_ns_ = clock_.nsecsElapsed();
  ++inputs_posted_;
  QApplication::postEvent(view, wheel);
}

bool ResponsivenessProbe::eventFilter(QObject* watched, QEvent* event) {
  if (watched == input_view_ && event->type() == QEvent::Wheel && posted_ns_ >= 0) {
    delivered_ns_ = clock_.nsecsElapsed();
    pending_posted_ns_ = posted_ns_;
    posted_ns_ = -1;
  }
  return QObject::eventFilter(watched, event);
}

void ResponsivenessProbe::OnRenderStart(int view) {
  render_start_ns_[view] = clock_.nsecsElapsed();
}

void ResponsivenessProbe::OnRenderEnd(int view) {
  const qint64 now = clock_.nsecsElapsed();
  if (running_ && render_start_ns_[view] >= 0)
    render_ms_[view].push_back((now - render_start_ns_[view]) / 1e6);
  render_start_ns_[view] = -1;
  // The input view's first render since the wheel event arrived shows it.
  if (view == 0 && delivered_ns_ >= 0) {
    if (running_) input_ms_.push_back((now - pending_posted_ns_) / 1e6);
    delivered_ns_ = -1;
  }
}

QJsonObject ResponsivenessProbe::Report() const {
  std::vector<double> all;
  QJsonArray by_view;
  for (const auto& v : render_ms_) {
    all.insert(all.end(), v.begin(), v.end());
    by_view.append(Summary(v));
  }
  QJsonObject o;
  o["frame_ms"] = Summary(all);
  o["render_ms_by_view"] = by_view;
  o["event_loop_late_ms"] = Summary(late_ms_);
  o["input_latency_ms"] = Summary(input_ms_);
  o["inputs_posted"] = inputs_posted_;
  o["inputs_measured"] = static_cast<double>(input_ms_.size());
  return o;
}

}  // namespace classmate::gui
