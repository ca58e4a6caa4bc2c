// RobotServer's navigation messages (docs/protocol.md §8, "Navigation"): the
// rules are NavigationRouter's; here the server supplies what it knows and
// answers refusals.
#include <boost/asio/post.hpp>

#include "net/server.h"
#include "net/server_session.h"

namespace classmate::net {

NavigationRouter::Hooks RobotServer::NavigationHooks() {
  NavigationRouter::Hooks hooks;
  hooks.now = [this] { return Now(); };
  hooks.post = [this](std::function<void()> fn) {
    std::weak_ptr<int> alive = alive_;
    boost::asio::post(io_, [alive, fn = std::move(fn)] {
      if (alive.lock()) fn();
    });
  };
  hooks.broadcast = [this](v1::RobotMessage& m) {
    for (auto& [ptr, session] : connections_) {
      if (session->authenticated_ && session->conn_->open()) session->Send(m, false);
    }
  };
  return hooks;
}

void RobotServer::OnNavigation(Session& session, const v1::ConsoleMessage& message) {
  NavigationRouter::Context context;
  context.lease_holder = lease_.HeldBy(session.id_);
  context.can_move = backend_.CanMove();
  context.estop_latched = safety_.estop_latched();
  const auto refusal = navigation_.OnMessage(message, context);
  if (!refusal) return;
  counters_.refused_commands++;
  const char* what = message.has_goal() ? "goal" : message.has_cancel_goal() ? "cancel" : "zones";
  Log(std::string("refused ") + what + (refusal->goal_id ? " " + std::to_string(refusal->goal_id) : "") +
      " from '" + session.name_ + "' (session " + std::to_string(session.id_) + ", " + session.conn_->peer() +
      "): " + refusal->why);
  v1::RobotMessage m;
  auto* e = m.mutable_error();
  e->set_code(refusal->code);
  e->set_message(refusal->why);
  e->set_ref_seq(refusal->goal_id);
  e->set_ref_message(static_cast<std::uint32_t>(message.msg_case()));
  session.Send(m, false);
}

}  // namespace classmate::net
