# A user's own registration plugin, built outside the ladderflow tree
# against an installed ladderflow:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/where/ladderflow/is/installed
#   cmake --build build
#   LADDERFLOW_PLUGIN_PATH=$PWD/build/plugins ladderflow run graph.yaml
cmake_minimum_required(VERSION 3.20)
project(centroid_registration LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)

find_package(ladderflow REQUIRED)

# The family in the name (registration_...) is what the registry looks for
# when a graph asks for a `registration.*` node type.
ladderflow_add_plugin(registration_centroid SOURCES centroid_registration.cpp)
