# The Python module `ladderflow` (docs/python.md): pybind11 over the
# session. Built into build/python when Python 3 (interpreter and headers)
# and pybind11 are found (Debian: python3-dev pybind11-dev python3-pybind11,
# and python3-numpy at run time); otherwise left out with a message.

function(ladderflow_python_imports python modules out)
  execute_process(COMMAND ${python} -c "import ${modules}" RESULT_VARIABLE status OUTPUT_QUIET ERROR_QUIET)
  if(status EQUAL 0)
    set(${out} TRUE PARENT_SCOPE)
  else()
    set(${out} FALSE PARENT_SCOPE)
  endif()
endfunction()

# The first python3 on PATH may be one without numpy (a pyenv shim); then
# Debian's own serves, for which scripts/setup.sh installs numpy and pytest.
# -DPython3_EXECUTABLE=... chooses another.
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  find_program(LADDERFLOW_FIRST_PYTHON3 python3)
  if(LADDERFLOW_FIRST_PYTHON3)
    ladderflow_python_imports(${LADDERFLOW_FIRST_PYTHON3} numpy first_has_numpy)
    if(NOT first_has_numpy)
      ladderflow_python_imports(/usr/bin/python3 numpy system_has_numpy)
      if(system_has_numpy)
        set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python interpreter the module is built for")
      endif()
    endif()
  endif()
  unset(LADDERFLOW_FIRST_PYTHON3 CACHE)
endif()

find_package(Python3 3.7 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND AND TARGET ladderflow_session)
  # After Python3: pybind11 then uses FindPython's interpreter, not its own search.
  find_package(pybind11 2.6 CONFIG)
endif()
if(NOT TARGET ladderflow_session)
  message(STATUS "The Python module is not built: it runs graphs through apps/session (ladderflow_session)")
  return()
elseif(NOT (Python3_FOUND AND pybind11_FOUND))
  message(STATUS "The Python module is not built: it needs Python 3 with its headers and pybind11 "
                 "(Debian: python3-dev pybind11-dev python3-pybind11)")
  return()
endif()

# NO_EXTRAS: no LTO (the session and the framework are not built for it) and no strip.
pybind11_add_module(ladderflow_python NO_EXTRAS module.cpp convert.cpp)
set_target_properties(ladderflow_python PROPERTIES
  OUTPUT_NAME ladderflow
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_compile_definitions(ladderflow_python PRIVATE LADDERFLOW_VERSION="${PROJECT_VERSION}")
target_link_libraries(ladderflow_python PRIVATE ladderflow_session ladderflow_framework nlohmann_json::nlohmann_json)
# Graphs run their plugins, which the registry finds beside the framework
# library: build them with the module.
add_dependencies(ladderflow_python ladderflow_io ladderflow_filters ladderflow_geometry ladderflow_features
  ladderflow_registration ladderflow_registration_fpfh ladderflow_verification)

# Installed where the interpreter looks under the prefix: Debian's own
# folder for /usr, python3.X/dist-packages otherwise (on Debian, on the
# path for /usr/local; for another prefix, on PYTHONPATH).
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(python_dir_default lib/python3/dist-packages)
else()
  set(python_dir_default lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages)
endif()
set(LADDERFLOW_PYTHON_INSTALL_DIR ${python_dir_default} CACHE STRING
  "Where cmake --install puts the Python module (relative: under the prefix)")
# The module finds the framework library, and through it the plugins, by
# a path relative to itself, so the installed tree may be moved.
if(IS_ABSOLUTE "${LADDERFLOW_PYTHON_INSTALL_DIR}")
  set_target_properties(ladderflow_python PROPERTIES INSTALL_RPATH "${CMAKE_INSTALL_FULL_LIBDIR}")
else()
  file(RELATIVE_PATH module_to_libdir /prefix/${LADDERFLOW_PYTHON_INSTALL_DIR} /prefix/${CMAKE_INSTALL_LIBDIR})
  string(REGEX REPLACE "/$" "" module_to_libdir "${module_to_libdir}")
  set_target_properties(ladderflow_python PROPERTIES INSTALL_RPATH "$ORIGIN/${module_to_libdir}")
endif()
install(TARGETS ladderflow_python LIBRARY DESTINATION ${LADDERFLOW_PYTHON_INSTALL_DIR})

# For tests/CMakeLists.txt, which registers tests/python when the module is built.
set(LADDERFLOW_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} CACHE INTERNAL "The interpreter the Python module is built for")
