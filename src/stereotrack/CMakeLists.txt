# The shared layers in layer order (DESIGN.md): each may only link the ones above it in this
# list (STEREOTRACK_LAYERS in cmake/stereotrack_helpers.cmake says the same and checks it).
add_subdirectory(util)
add_subdirectory(core)
add_subdirectory(imgproc)
add_subdirectory(estimate)
add_subdirectory(detect)
add_subdirectory(calib)
add_subdirectory(io)
add_subdirectory(sim)
add_subdirectory(viz)
add_subdirectory(eval)
add_subdirectory(runner)

# The applications: each one folder with everything only it uses, over the shared layers; none
# links another.
add_subdirectory(pen)
add_subdirectory(ball)
add_subdirectory(markerpen)
add_subdirectory(planes)
