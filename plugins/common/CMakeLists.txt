# Building blocks shared by several plugins, one place each: dense indices, the
# 1-ring adjacency, face normals and the exponential in vector lanes (geometry); the
# umbrella-operator smoothing of the laplacian and taubin filters, which 3DWPM2 also
# uses (smoothing); the flat surface graph, the sphere-clipped neighbourhood walk,
# the normal-cycle curvature tensor of MSDM and MSDM2 and the closest point of a
# surface along the graph's Morton curve (curvature).
add_library(meshqa_geometry STATIC geometry.cpp unit_scale.cpp exp_lanes.cpp)
add_library(meshqa_smoothing STATIC smoothing.cpp)
add_library(meshqa_curvature STATIC surface_graph.cpp curvature.cpp principal_lanes.cpp closest_point_tree.cpp)
foreach(lib meshqa_geometry meshqa_smoothing meshqa_curvature)
  target_include_directories(${lib} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  meshqa_set_warnings(${lib})
  meshqa_use_pch(${lib})
endforeach()
target_link_libraries(meshqa_geometry PUBLIC meshqa::core)
target_link_libraries(meshqa_smoothing PUBLIC meshqa_geometry TBB::tbb)
target_link_libraries(meshqa_curvature PUBLIC meshqa_geometry TBB::tbb)
# The vector lanes of the exponential, of the tensor eigenvalues and of the box
# distances round like their scalar code only without contraction into FMA; their
# flags differ from the precompiled header's.
set_source_files_properties(exp_lanes.cpp principal_lanes.cpp closest_point_tree.cpp
                            PROPERTIES COMPILE_OPTIONS "-ffp-contract=off" SKIP_PRECOMPILE_HEADERS ON)
