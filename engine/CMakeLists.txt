# The engine: plain C++ in, plain C++ out. No Qt, no VTK, no sockets here.
add_subdirectory(common)
add_subdirectory(world)
add_subdirectory(io)
add_subdirectory(sim)
add_subdirectory(slam)
add_subdirectory(eval)
add_subdirectory(nav)
