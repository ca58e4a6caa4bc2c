classmate_test(net_unit_test
  SOURCES frame_test.cc crypto_test.cc handshake_test.cc safety_test.cc safety_config_test.cc
          protective_stop_test.cc scan_world.cc convert_test.cc recording_test.cc
          console_messages_test.cc auth_throttle_test.cc navigation_router_test.cc test_navigator.cc
  DEPS classmate_net)
classmate_test(net_link_test
  SOURCES link_test.cc attack_test.cc replay_test.cc protocol_rules_test.cc navigation_link_test.cc
          control_loop_test.cc safety_report_test.cc test_backend.cc raw_console.cc test_navigator.cc
  DEPS classmate_net)
target_compile_options(net_link_test PRIVATE -Wno-null-dereference)  # Boost.Asio, see net/CMakeLists.txt
classmate_test(net_sim_link_test
  SOURCES sim_link_test.cc test_backend.cc
  DEPS classmate_net_sim classmate_world)
target_compile_options(net_sim_link_test PRIVATE -Wno-null-dereference)
classmate_test(net_daemon_test
  SOURCES daemon_test.cc test_backend.cc raw_console.cc
  DEPS classmate_net_sim classmate_world)
target_compile_options(net_daemon_test PRIVATE -Wno-null-dereference)
add_dependencies(net_daemon_test classmate-robot)
