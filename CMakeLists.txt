# DanceNet3D in C++: one project, one static library per module, one `dancenet` binary.
#
# Modules are discovered from the source tree: src/<module>/*.cpp becomes the static
# library dancenet_<module>, tests/<module>/*.cpp becomes the GoogleTest binary
# test_<module>, bench/*.cpp the Google Benchmark binary. A module's dependencies on
# other modules are listed once, in DANCENET_MODULE_DEPS below (docs/design.md's order).
cmake_minimum_required(VERSION 3.22)
project(dancenet VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DANCENET_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(DANCENET_NATIVE "Optimise for the building machine's CPU (-march=native)" ON)
option(DANCENET_TESTS "Build the GoogleTest suites" ON)
option(DANCENET_BENCH "Build the Google Benchmark micro-benchmarks" ON)

include(GNUInstallDirs)

# -Wno-maybe-uninitialized: GCC 12 reports false positives inside Eigen's AVX-512 intrinsics
# (thousands of lines per build) that would bury real warnings.
add_compile_options(-Wall -Wextra -Wno-sign-compare -Wno-maybe-uninitialized)
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  add_compile_options(-O3)
endif()
if(DANCENET_NATIVE)
  add_compile_options(-march=native)
endif()
if(DANCENET_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# ---- dependencies (Debian packages; tools/setup installs them) ----------------------
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SNDFILE REQUIRED IMPORTED_TARGET sndfile)
pkg_check_modules(SOXR REQUIRED IMPORTED_TARGET soxr)
pkg_check_modules(KISSFFT REQUIRED IMPORTED_TARGET kissfft-float)
pkg_check_modules(FLUIDSYNTH REQUIRED IMPORTED_TARGET fluidsynth)  # real instruments for synthetic songs
find_path(CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)
find_path(TINYGLTF_INCLUDE_DIR tiny_gltf.h PATH_SUFFIXES tinygltf REQUIRED)
find_package(TinyGLTF REQUIRED CONFIG)  # Debian builds tinygltf's implementation as libtinygltf.so
find_package(ZLIB REQUIRED)            # PNG previews

# Which external libraries each module links (PUBLIC: its headers may use them).
set(DANCENET_EXTERNAL_core   Eigen3::Eigen nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX)
set(DANCENET_EXTERNAL_audio  Eigen3::Eigen nlohmann_json::nlohmann_json PkgConfig::SNDFILE PkgConfig::SOXR PkgConfig::KISSFFT)
set(DANCENET_EXTERNAL_motion Eigen3::Eigen nlohmann_json::nlohmann_json)
set(DANCENET_EXTERNAL_synth  Eigen3::Eigen OpenMP::OpenMP_CXX PkgConfig::FLUIDSYNTH)
set(DANCENET_EXTERNAL_data   OpenMP::OpenMP_CXX)
set(DANCENET_EXTERNAL_export Eigen3::Eigen nlohmann_json::nlohmann_json TinyGLTF::TinyGLTF ZLIB::ZLIB)

# Module → the project modules it includes (a module uses only those above it in docs/design.md):
# PUBLIC those its public headers include, PRIVATE those only its sources include. Exactly
# what the #include lines say; tests/e2e/module_deps_test.cpp checks it both ways.
set(DANCENET_MODULES core audio motion model data synth train eval export generate)
set(DANCENET_MODULE_DEPS_audio    PRIVATE core)
set(DANCENET_MODULE_DEPS_motion   PRIVATE core)
set(DANCENET_MODULE_DEPS_model    PUBLIC core)
set(DANCENET_MODULE_DEPS_data     PUBLIC motion PRIVATE core audio)
set(DANCENET_MODULE_DEPS_synth    PUBLIC motion PRIVATE audio data)
set(DANCENET_MODULE_DEPS_train    PUBLIC core model data)
set(DANCENET_MODULE_DEPS_eval     PUBLIC motion data PRIVATE core)
set(DANCENET_MODULE_DEPS_export   PUBLIC motion PRIVATE core)
set(DANCENET_MODULE_DEPS_generate PUBLIC audio motion model data eval export PRIVATE core)

set(DANCENET_LIBS "")
foreach(mod IN LISTS DANCENET_MODULES)
  file(GLOB srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${mod}/*.cpp)
  if(NOT srcs)
    continue()
  endif()
  add_library(dancenet_${mod} STATIC ${srcs})
  target_include_directories(dancenet_${mod} PUBLIC ${PROJECT_SOURCE_DIR}/include
                             PRIVATE ${CLI11_INCLUDE_DIR} ${TINYGLTF_INCLUDE_DIR})
  target_link_libraries(dancenet_${mod} PUBLIC ${DANCENET_EXTERNAL_${mod}} Eigen3::Eigen nlohmann_json::nlohmann_json)
  set(deps "")
  foreach(dep IN LISTS DANCENET_MODULE_DEPS_${mod})
    if(dep STREQUAL "PUBLIC" OR dep STREQUAL "PRIVATE")
      list(APPEND deps ${dep})
    else()
      list(APPEND deps dancenet_${dep})
    endif()
  endforeach()
  if(deps)
    target_link_libraries(dancenet_${mod} ${deps})
  endif()
  target_compile_definitions(dancenet_${mod} PUBLIC DANCENET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  list(APPEND DANCENET_LIBS dancenet_${mod})
endforeach()

# Where an installed tree keeps share/dancenet relative to its bin/ and lib/ folders (the
# default GNU layout: ../share/dancenet), so core::resource_path finds it wherever the tree
# is installed (cmake --install --prefix P) or moved.
file(RELATIVE_PATH DANCENET_BIN_TO_SHARE ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DATADIR}/dancenet)
file(RELATIVE_PATH DANCENET_LIB_TO_SHARE ${CMAKE_INSTALL_FULL_LIBDIR} ${CMAKE_INSTALL_FULL_DATADIR}/dancenet)
set_source_files_properties(${PROJECT_SOURCE_DIR}/src/core/resources.cpp PROPERTIES COMPILE_DEFINITIONS
  "DANCENET_BIN_TO_SHARE=\"${DANCENET_BIN_TO_SHARE}\";DANCENET_LIB_TO_SHARE=\"${DANCENET_LIB_TO_SHARE}\"")

# ---- the command-line binary ----------------------------------------------------------
# CLI sources are compiled straight into the executable (not a static library), so each
# subcommand file's self-registration object is always linked in.
file(GLOB cli_srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(dancenet ${cli_srcs})
target_include_directories(dancenet PRIVATE ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/src
                           ${CLI11_INCLUDE_DIR} ${TINYGLTF_INCLUDE_DIR})
target_link_libraries(dancenet PRIVATE ${DANCENET_LIBS})

# ---- tests ----------------------------------------------------------------------------
if(DANCENET_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  foreach(mod IN LISTS DANCENET_MODULES ITEMS e2e)
    file(GLOB tsrcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/${mod}/*.cpp)
    if(NOT tsrcs)
      continue()
    endif()
    add_executable(test_${mod} ${tsrcs})
    target_include_directories(test_${mod} PRIVATE ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR}/src
                               ${TINYGLTF_INCLUDE_DIR})
    target_link_libraries(test_${mod} PRIVATE ${DANCENET_LIBS} GTest::gtest GTest::gtest_main)
    target_compile_definitions(test_${mod} PRIVATE
      DANCENET_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/fixtures"
      DANCENET_BINARY="$<TARGET_FILE:dancenet>")
    add_dependencies(test_${mod} dancenet)
    gtest_discover_tests(test_${mod} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${mod})
  endforeach()
endif()

# ---- micro-benchmarks -----------------------------------------------------------------
if(DANCENET_BENCH)
  file(GLOB bsrcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/bench/*.cpp)
  if(bsrcs)
    find_package(benchmark REQUIRED)
    add_executable(dancenet_bench ${bsrcs})
    target_include_directories(dancenet_bench PRIVATE ${PROJECT_SOURCE_DIR}/src)
    target_link_libraries(dancenet_bench PRIVATE ${DANCENET_LIBS} benchmark::benchmark benchmark::benchmark_main)
  endif()
endif()
