# One library per family: a graph opens only the families it uses.
# A new node type is one source file added to its family's list.
# Debian's VTK 9.1 (pulled in by PCL's io) names MPI::MPI_C without finding it.
find_package(MPI COMPONENTS C REQUIRED)
find_package(PCL 1.13 REQUIRED COMPONENTS common io filters kdtree search sample_consensus segmentation features registration)

set(LADDERFLOW_PCL_LIBRARIES ${PCL_LIBRARIES})

ladderflow_add_plugin(testing SOURCES
  testing/synthetic_cloud.cpp
  testing/accumulate.cpp
  testing/fail.cpp
  testing/cloud_sink.cpp)

ladderflow_add_plugin(geometry SOURCES
  geometry/box_from_pose.cpp
  geometry/transform_cloud.cpp
  geometry/compose_poses.cpp
  geometry/select_pose.cpp
  geometry/select_scalar.cpp
  geometry/ladder_description.cpp
  geometry/gravity_frame.cpp)

# The io family's own readers and writers, built once for both of its
# libraries. PCL's io library is not among what they link: it pulls in
# some 30 VTK and Qt libraries, tens of milliseconds of every start-up.
add_library(ladderflow_io_files OBJECT
  io/cloud_file.cpp
  io/cloud_write.cpp
  io/pcd_header_check.cpp
  io/pcd_read.cpp
  io/ply_file.cpp
  io/mesh_file.cpp)
target_link_libraries(ladderflow_io_files PRIVATE ladderflow_framework Boost::boost)
set_target_properties(ladderflow_io_files PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
# A bare-points model's normals (mesh_file.cpp) are PCL's NormalEstimation,
# compiled from its templates: only pcl_common and FLANN remain.
set(LADDERFLOW_IO_PCL_LIBRARIES ${PCL_COMMON_LIBRARIES} FLANN::FLANN)

ladderflow_add_plugin(io SOURCES
  io/read_cloud.cpp
  io/write_cloud.cpp
  io/read_model.cpp
  LIBRARIES ladderflow_io_files ${LADDERFLOW_IO_PCL_LIBRARIES})

# The same node types through PCL's readers and writers, selectable by
# name (io.read_cloud_pcl ...): the registry opens libladderflow_io.so
# first and this library only for a type the first does not have.
ladderflow_add_plugin(io_pcl SOURCES
  io_pcl/pcl_cloud_files.cpp
  io_pcl/pcl_mesh_files.cpp
  io_pcl/read_cloud_pcl.cpp
  io_pcl/write_cloud_pcl.cpp
  io_pcl/read_model_pcl.cpp
  LIBRARIES ladderflow_io_files ${LADDERFLOW_PCL_LIBRARIES})

ladderflow_add_plugin(filters SOURCES
  filters/crop_box.cpp
  filters/voxel_grid.cpp
  filters/remove_planes.cpp
  filters/remove_large_clusters.cpp
  filters/remove_small_patches.cpp
  filters/remove_outliers.cpp
  filters/facing_viewpoint.cpp
  filters/remove_veil_points.cpp
  filters/remove_round_walls.cpp
  LIBRARIES ${LADDERFLOW_PCL_LIBRARIES})

ladderflow_add_plugin(features SOURCES
  features/normals.cpp
  features/vector_pair_keypoints.cpp
  LIBRARIES ${LADDERFLOW_PCL_LIBRARIES})

ladderflow_add_plugin(registration SOURCES
  registration/icp.cpp
  registration/icp_cloud.cpp
  registration/ladder_axis.cpp
  registration/fpfh_ransac.cpp
  LIBRARIES ${LADDERFLOW_PCL_LIBRARIES})

ladderflow_add_plugin(verification SOURCES
  verification/model_coverage.cpp
  LIBRARIES ${LADDERFLOW_PCL_LIBRARIES})

foreach(family io_files io io_pcl filters features registration verification)
  target_include_directories(ladderflow_${family} PRIVATE ${PCL_INCLUDE_DIRS})
  target_compile_definitions(ladderflow_${family} PRIVATE ${PCL_DEFINITIONS})
endforeach()

# The dynamic loader resolves every symbol reference of a library it loads
# for a plugin by searching the plugin's dependencies breadth first, in the
# order the plugin names them. PCL's libraries are linked with -z now and
# hold some 230 000 references, most to themselves (pcl_features alone
# 116 000): naming them first, the largest first, lets each find its own
# symbols at the head of the search (10 ms of each start-up). Only
# libraries these plugins load anyway (pcl_segmentation needs them all).
set(LADDERFLOW_PCL_SEARCH_ORDER ${PCL_FEATURES_LIBRARY} ${PCL_SEGMENTATION_LIBRARY} ${PCL_SAMPLE_CONSENSUS_LIBRARY}
  ${PCL_FILTERS_LIBRARY} ${PCL_SEARCH_LIBRARY} ${PCL_KDTREE_LIBRARY})
foreach(family filters features registration verification)
  target_link_options(ladderflow_${family} PRIVATE "LINKER:--push-state,--no-as-needed" ${LADDERFLOW_PCL_SEARCH_ORDER}
    "LINKER:--pop-state")
endforeach()
