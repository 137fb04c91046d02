cmake_minimum_required(VERSION 3.25)
project(obspace VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(OBSPACE_BUILD_TESTS "Build the test suite" ON)
option(OBSPACE_BUILD_BENCH "Build the benchmark programs" ON)
# The LibTorch SAC backend (reference of the fused engine): a library of its
# own and the obspace-torch binary; the default obspace binary never loads
# LibTorch. The tests and sac_bench need it (scripts/setup.sh builds it).
option(OBSPACE_WITH_TORCH "Build the LibTorch backend, obspace-torch, the tests and sac_bench" ON)

# Dependencies: all from Debian packages (scripts/setup.sh installs them).
find_package(mujoco REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(spdlog REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)
if(OBSPACE_WITH_TORCH)
  find_package(Torch REQUIRED)
else()
  set(OBSPACE_BUILD_TESTS OFF)
  set(OBSPACE_BUILD_BENCH OFF)
endif()
find_package(BLAS REQUIRED)
# oneDNN (Debian's libdnnl-dev, 2.6): the fused engine's default GEMM kernel
# (rl/gemm.h); it runs on GNU OpenMP, whose thread count the engine sets.
find_package(dnnl REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(MPI REQUIRED COMPONENTS CXX)
find_package(PkgConfig REQUIRED)
# tcmalloc keeps large blocks instead of returning them to the OS after every
# update (glibc's default cost LibTorch updates 2.5-3.3x here).
pkg_check_modules(TCMALLOC REQUIRED IMPORTED_TARGET libtcmalloc_minimal)

# -Wno-restrict: GCC 12 false positive on std::string concatenation (GCC bug 105329).
set(OBSPACE_WARNINGS -Wall -Wextra -Wpedantic -Wno-missing-field-initializers -Wno-restrict)

# Built-in MJCF models, compiled into the library.
file(GLOB OBSPACE_MODEL_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/models/*.xml ${PROJECT_SOURCE_DIR}/models/tasks/*.yaml)
set(OBSPACE_EMBEDDED_CC ${PROJECT_BINARY_DIR}/generated/embedded_models.cc)
add_custom_command(
  OUTPUT ${OBSPACE_EMBEDDED_CC}
  COMMAND ${CMAKE_COMMAND} -DOUT=${OBSPACE_EMBEDDED_CC} "-DMODEL_FILES=${OBSPACE_MODEL_FILES}"
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_models.cmake
  DEPENDS ${OBSPACE_MODEL_FILES} ${PROJECT_SOURCE_DIR}/cmake/embed_models.cmake
  COMMENT "Embedding MJCF models"
  VERBATIM)

# One static library per room (docs/architecture.md), linked in layer
# order. A room sees the headers of itself and of the rooms below it that it
# names here, nothing else: each room's headers are reached through a folder
# of their own (build/rooms/<room>/obspace/<room> -> src/obspace/<room>), so
# an #include that runs up a layer, or sideways to a room not named, does not
# build. Keep this table and the architecture page's in step.
set(OBSPACE_ROOMS util config sim models tasks obs env rl search study render report deploy)
set(OBSPACE_ROOM_DEPS_util "")
set(OBSPACE_ROOM_DEPS_config util)
set(OBSPACE_ROOM_DEPS_sim "")
set(OBSPACE_ROOM_DEPS_models "")
set(OBSPACE_ROOM_DEPS_tasks config models sim util)
set(OBSPACE_ROOM_DEPS_obs config sim util)
set(OBSPACE_ROOM_DEPS_env obs sim tasks util)
set(OBSPACE_ROOM_DEPS_rl config env obs tasks util)
set(OBSPACE_ROOM_DEPS_search obs rl util)
set(OBSPACE_ROOM_DEPS_study config obs rl search tasks util)
set(OBSPACE_ROOM_DEPS_render env rl util)
set(OBSPACE_ROOM_DEPS_report obs render rl search study tasks util)
set(OBSPACE_ROOM_DEPS_deploy env obs rl study tasks util)
set(OBSPACE_ROOM_DEPS_torch rl)
# Libraries from outside, for every room.
add_library(obspace_external INTERFACE)
target_link_libraries(obspace_external INTERFACE mujoco::mujoco yaml-cpp spdlog::spdlog fmt::fmt
                                                 SQLite::SQLite3 Threads::Threads
                                                 ${BLAS_LIBRARIES} ${CMAKE_DL_LIBS}
                                                 MPI::MPI_CXX DNNL::dnnl ${OpenMP_gomp_LIBRARY})
target_compile_definitions(obspace_external INTERFACE OBSPACE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
function(obspace_room_headers room)
  set(dir ${PROJECT_BINARY_DIR}/rooms/${room}/obspace)
  file(MAKE_DIRECTORY ${dir})
  if(NOT EXISTS ${dir}/${room})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/src/obspace/${room} ${dir}/${room} SYMBOLIC)
  endif()
endfunction()
foreach(room ${OBSPACE_ROOMS} torch)
  obspace_room_headers(${room})
endforeach()
foreach(room ${OBSPACE_ROOMS})
  file(GLOB room_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/obspace/${room}/*.cc)
  if(room STREQUAL "models")
    list(APPEND room_sources ${OBSPACE_EMBEDDED_CC})
  endif()
  if(room_sources)
    add_library(obspace_${room} STATIC ${room_sources})
  else()
    add_library(obspace_${room} INTERFACE)
  endif()
  get_target_property(kind obspace_${room} TYPE)
  set(scope PUBLIC)
  if(kind STREQUAL "INTERFACE_LIBRARY")
    set(scope INTERFACE)
  else()
    target_compile_options(obspace_${room} PRIVATE ${OBSPACE_WARNINGS})
    set_target_properties(obspace_${room} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  endif()
  target_include_directories(obspace_${room} ${scope} ${PROJECT_BINARY_DIR}/rooms/${room})
  set(deps obspace_external)
  foreach(dep ${OBSPACE_ROOM_DEPS_${room}})
    list(APPEND deps obspace_${dep})
  endforeach()
  target_link_libraries(obspace_${room} ${scope} ${deps})
endforeach()
# Everything, for the programs on top (the CLI, tests, benchmarks, Python).
add_library(obspace_lib INTERFACE)
target_include_directories(obspace_lib INTERFACE ${PROJECT_SOURCE_DIR}/src)
foreach(room ${OBSPACE_ROOMS})
  target_link_libraries(obspace_lib INTERFACE obspace_${room})
endforeach()
# The fused SAC backend's elementwise loops (Adam's sqrt, tanh/exp) vectorize
# only when math functions need not set errno (nothing in it reads errno).
set_source_files_properties(${PROJECT_SOURCE_DIR}/src/obspace/rl/fused_sac.cc PROPERTIES COMPILE_OPTIONS
                            -fno-math-errno)
# Provenance of checkpoints and records: the commit when the build was
# configured (scripts/setup.sh reconfigures on every run), "+dirty" when the
# tree had uncommitted changes to tracked files.
execute_process(COMMAND git -C ${PROJECT_SOURCE_DIR} rev-parse --short=12 HEAD OUTPUT_VARIABLE OBSPACE_GIT_COMMIT
                OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE git_rc)
if(NOT git_rc EQUAL 0 OR OBSPACE_GIT_COMMIT STREQUAL "")
  set(OBSPACE_GIT_COMMIT "unknown")
else()
  execute_process(COMMAND git -C ${PROJECT_SOURCE_DIR} diff --quiet HEAD -- src apps CMakeLists.txt models
                  RESULT_VARIABLE dirty_rc)
  if(NOT dirty_rc EQUAL 0)
    string(APPEND OBSPACE_GIT_COMMIT "+dirty")
  endif()
endif()
set_source_files_properties(${PROJECT_SOURCE_DIR}/src/obspace/util/provenance.cc PROPERTIES COMPILE_DEFINITIONS
                            "OBSPACE_GIT_COMMIT=\"${OBSPACE_GIT_COMMIT}\";OBSPACE_VERSION=\"${PROJECT_VERSION}\"")
# The allocator of obspace's own programs (the CLI, tests, benchmarks). The
# Python module does not link it: a malloc replaced after Python started
# would free memory glibc allocated.
add_library(obspace_tcmalloc INTERFACE)
target_link_libraries(obspace_tcmalloc INTERFACE PkgConfig::TCMALLOC)

# The CLI: main.cc and one file per command.
file(GLOB OBSPACE_APP_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/apps/*.cc)
add_executable(obspace ${OBSPACE_APP_SOURCES})
target_compile_options(obspace PRIVATE ${OBSPACE_WARNINGS})
target_include_directories(obspace PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(obspace PRIVATE obspace_lib obspace_tcmalloc CLI11::CLI11)

if(OBSPACE_WITH_TORCH)
  file(GLOB OBSPACE_TORCH_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/obspace/torch/*.cc)
  add_library(obspace_torch STATIC ${OBSPACE_TORCH_SOURCES})
  target_compile_options(obspace_torch PRIVATE ${OBSPACE_WARNINGS})
  target_include_directories(obspace_torch PUBLIC ${PROJECT_BINARY_DIR}/rooms/torch)
  target_link_libraries(obspace_torch PUBLIC obspace_rl obspace_tcmalloc ${TORCH_LIBRARIES})
  target_link_libraries(obspace_torch INTERFACE obspace_lib)
  # The same CLI with the LibTorch backend registered (--backend torch).
  add_executable(obspace-torch ${OBSPACE_APP_SOURCES})
  target_compile_options(obspace-torch PRIVATE ${OBSPACE_WARNINGS})
  target_include_directories(obspace-torch PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(obspace-torch PRIVATE OBSPACE_WITH_TORCH)
  target_link_libraries(obspace-torch PRIVATE obspace_torch CLI11::CLI11)
endif()

# The Python package (python/obspace) and its C++ core, built with pybind11
# into build/python/obspace/; scripts/setup.sh puts build/python on the
# system Python's path. Off when pybind11 or NumPy is missing.
option(OBSPACE_BUILD_PYTHON "Build the Python module (needs pybind11-dev, python3-dev, python3-numpy)" ON)
if(OBSPACE_BUILD_PYTHON)
  # Debian's own Python (python3-numpy is installed for it), not one first on PATH.
  if(NOT Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  if(SKBUILD)
    # `pip install .` (pyproject.toml): the interpreter running pip, whose
    # isolated build environment has no NumPy (the bindings need none to
    # compile; numpy is the package's run-time dependency).
    find_package(Python 3 COMPONENTS Interpreter Development.Module REQUIRED)
    set(PYBIND11_FINDPYTHON ON)
    find_package(pybind11 CONFIG)
    if(NOT pybind11_FOUND OR pybind11_VERSION VERSION_LESS 2.12)
      message(FATAL_ERROR "obspace: pip install needs pybind11 2.12 or later (pyproject.toml's build requirement; "
                          "found '${pybind11_VERSION}' at '${pybind11_DIR}')")
    endif()
    message(STATUS "obspace: pybind11 ${pybind11_VERSION} from ${pybind11_DIR}")
  else()
    find_package(Python 3 COMPONENTS Interpreter Development.Module NumPy)
    set(PYBIND11_FINDPYTHON ON)
    find_package(pybind11 CONFIG)
    if(NOT pybind11_FOUND OR NOT Python_NumPy_FOUND)
      message(WARNING "obspace: the Python module is not built (install pybind11-dev python3-dev python3-numpy)")
      set(OBSPACE_BUILD_PYTHON OFF)
    endif()
  endif()
endif()
if(OBSPACE_BUILD_PYTHON)
  set(OBSPACE_PY_DIR ${PROJECT_BINARY_DIR}/python/obspace)
  pybind11_add_module(obspace_py_core MODULE ${PROJECT_SOURCE_DIR}/python/bindings.cc)
  set_target_properties(obspace_py_core PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${OBSPACE_PY_DIR})
  target_compile_options(obspace_py_core PRIVATE ${OBSPACE_WARNINGS})
  target_compile_definitions(obspace_py_core PRIVATE OBSPACE_CLI_PATH="$<TARGET_FILE:obspace>")
  target_link_libraries(obspace_py_core PRIVATE obspace_lib)
  # The pure-Python files next to the core (copied on every build).
  file(GLOB OBSPACE_PY_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/python/obspace/*.py)
  add_custom_target(obspace_py_files ALL
                    COMMAND ${CMAKE_COMMAND} -E make_directory ${OBSPACE_PY_DIR}
                    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${OBSPACE_PY_FILES} ${OBSPACE_PY_DIR}
                    DEPENDS ${OBSPACE_PY_FILES} COMMENT "Copying the obspace Python package")
  add_dependencies(obspace_py_core obspace_py_files obspace)
  if(SKBUILD)
    # The wheel: the package, its core, and the obspace program it runs
    # (obspace.cli() finds it in obspace/bin/).
    install(TARGETS obspace_py_core LIBRARY DESTINATION obspace)
    install(FILES ${OBSPACE_PY_FILES} DESTINATION obspace)
    install(TARGETS obspace RUNTIME DESTINATION obspace/bin)
  endif()
endif()

if(OBSPACE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(OBSPACE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
