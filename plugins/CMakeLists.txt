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
  geometry/next_hypothesis.cpp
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
  LIBRARIES ${PCL_COMMON_LIBRARIES} FLANN::FLANN)

ladderflow_add_plugin(features SOURCES
  features/normals.cpp
  features/vector_pair_keypoints.cpp
  LIBRARIES ${PCL_COMMON_LIBRARIES} FLANN::FLANN)

ladderflow_add_plugin(registration SOURCES
  registration/icp.cpp
  registration/icp_cloud.cpp
  registration/ladder_axis.cpp
  LIBRARIES ${PCL_COMMON_LIBRARIES} FLANN::FLANN)

# The FPFH baseline needs libpcl_features (its pair features are not a
# template), whose loading costs 30 ms: a library of its own, which the
# registry opens only for registration.fpfh_ransac, after the one above.
ladderflow_add_plugin(registration_fpfh SOURCES
  registration/fpfh_ransac.cpp
  LIBRARIES ${PCL_COMMON_LIBRARIES} pcl_features FLANN::FLANN)

ladderflow_add_plugin(verification SOURCES
  verification/model_coverage.cpp
  LIBRARIES ${PCL_COMMON_LIBRARIES} FLANN::FLANN)

foreach(family io_files io io_pcl filters features registration registration_fpfh verification)
  target_include_directories(ladderflow_${family} PRIVATE ${PCL_INCLUDE_DIRS})
  target_compile_definitions(ladderflow_${family} PRIVATE ${PCL_DEFINITIONS})
endforeach()

foreach(family filters features registration registration_fpfh verification)
  target_compile_definitions(ladderflow_${family} PRIVATE PCL_NO_PRECOMPILE)
endforeach()

