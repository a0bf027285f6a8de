# Modules in layer order (DESIGN.md): each may only link the ones above it in this list.
add_subdirectory(util)
add_subdirectory(core)
add_subdirectory(imgproc)
add_subdirectory(estimate)
add_subdirectory(detect)
add_subdirectory(track)
add_subdirectory(calib)
add_subdirectory(io)
add_subdirectory(pipeline)
add_subdirectory(sim)
add_subdirectory(viz)
# Scoring against truth joins io's tables, beside where the pipelines will sit.
add_subdirectory(eval)
