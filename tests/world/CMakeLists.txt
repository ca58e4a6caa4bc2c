classmate_test(world_test
  SOURCES
    rigid2_test.cc
    world_loader_test.cc
    floor_plan_test.cc
    room_generator_test.cc
  DEPS classmate_world)
