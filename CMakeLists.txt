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
# libdancenet is one library of one kind: shared (libdancenet.so, the default) or, with this
# option, static (libdancenet.a: every module the library needs in one archive; consumers link
# its dependencies, which the CMake package and dancenet.pc name).
option(DANCENET_STATIC "Build and install libdancenet as a static library (libdancenet.a) instead of a shared one" OFF)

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
pkg_check_modules(OGG REQUIRED IMPORTED_TARGET ogg)  # the embedded Vorbis stream's page checksums
pkg_check_modules(SOXR REQUIRED IMPORTED_TARGET soxr)
pkg_check_modules(KISSFFT REQUIRED IMPORTED_TARGET kissfft-float)
pkg_check_modules(FLUIDSYNTH REQUIRED IMPORTED_TARGET fluidsynth)  # real instruments for synthetic songs
find_path(CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)
find_path(TINYGLTF_INCLUDE_DIR tiny_gltf.h PATH_SUFFIXES tinygltf REQUIRED)
find_package(TinyGLTF REQUIRED CONFIG)  # Debian builds tinygltf's implementation as libtinygltf.so
find_package(ZLIB REQUIRED)            # PNG previews
# Video (.mp4: H.264 + AAC, .gif) through FFmpeg's libraries, when their -dev packages are
# installed; without them the program builds and `.mp4`/`.gif` say the build lacks FFmpeg.
pkg_check_modules(FFMPEG IMPORTED_TARGET libavcodec libavformat libswscale libavutil)

# Which external libraries each module links (PUBLIC: its headers may use them).
set(DANCENET_EXTERNAL_core   Eigen3::Eigen nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX)
set(DANCENET_EXTERNAL_audio  Eigen3::Eigen nlohmann_json::nlohmann_json PkgConfig::SNDFILE PkgConfig::OGG PkgConfig::SOXR PkgConfig::KISSFFT)
set(DANCENET_EXTERNAL_motion Eigen3::Eigen nlohmann_json::nlohmann_json)
set(DANCENET_EXTERNAL_synth  Eigen3::Eigen OpenMP::OpenMP_CXX PkgConfig::FLUIDSYNTH)
set(DANCENET_EXTERNAL_data   OpenMP::OpenMP_CXX)
set(DANCENET_EXTERNAL_export Eigen3::Eigen nlohmann_json::nlohmann_json TinyGLTF::TinyGLTF ZLIB::ZLIB OpenMP::OpenMP_CXX)
if(FFMPEG_FOUND)
  list(APPEND DANCENET_EXTERNAL_export PkgConfig::FFMPEG)
endif()
set(DANCENET_EXTERNAL_retarget TinyGLTF::TinyGLTF)

# Module → the project modules it includes (a module uses only those above it in docs/design.md):
# PUBLIC those its public headers include, PRIVATE those only its sources include. Exactly
# what the #include lines say; tests/e2e/module_deps_test.cpp checks it both ways.
set(DANCENET_MODULES core audio motion model data synth train eval export generate retarget capi)
set(DANCENET_MODULE_DEPS_audio    PRIVATE core)
set(DANCENET_MODULE_DEPS_motion   PRIVATE core)
set(DANCENET_MODULE_DEPS_model    PUBLIC core)
set(DANCENET_MODULE_DEPS_data     PUBLIC motion PRIVATE core audio)
set(DANCENET_MODULE_DEPS_synth    PUBLIC motion PRIVATE audio data core)
set(DANCENET_MODULE_DEPS_train    PUBLIC core model data)
set(DANCENET_MODULE_DEPS_eval     PUBLIC motion data PRIVATE core)
set(DANCENET_MODULE_DEPS_export   PUBLIC motion PRIVATE core audio)
set(DANCENET_MODULE_DEPS_generate PUBLIC audio motion model data eval export PRIVATE core)
set(DANCENET_MODULE_DEPS_retarget PUBLIC motion PRIVATE core data)
set(DANCENET_MODULE_DEPS_capi     PRIVATE audio model generate export)

# Every module is position-independent: libdancenet (the capi module, include/dancenet/dancenet.h)
# links them into one library. What the shared library exports is its version script's choice
# (src/capi/exports.map: the C API and the C++ API, namespace dancenet), so the modules keep
# default visibility; -fno-semantic-interposition lets GCC inline their functions as if they
# were hidden (no one interposes them). Inline functions stay hidden: a C++ caller compiles
# its own from the installed headers.
# The capi module is that library, not one of DANCENET_LIBS (the program does not link it).
set(DANCENET_LIBS "")
foreach(mod IN LISTS DANCENET_MODULES)
  file(GLOB srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${mod}/*.cpp)
  if(NOT srcs)
    continue()
  endif()
  set(kind STATIC)
  set(scope PUBLIC)
  if(mod STREQUAL "capi")
    set(kind SHARED)
    if(DANCENET_STATIC)
      set(kind STATIC)
    endif()
    set(scope PRIVATE)  # the modules' include paths, definitions and libraries are the library's own
  endif()
  add_library(dancenet_${mod} ${kind} ${srcs})
  set_target_properties(dancenet_${mod} PROPERTIES POSITION_INDEPENDENT_CODE ON VISIBILITY_INLINES_HIDDEN ON)
  target_compile_options(dancenet_${mod} PRIVATE -fno-semantic-interposition)
  target_include_directories(dancenet_${mod} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
                             PRIVATE ${CLI11_INCLUDE_DIR} ${TINYGLTF_INCLUDE_DIR})
  target_link_libraries(dancenet_${mod} ${scope} ${DANCENET_EXTERNAL_${mod}} Eigen3::Eigen nlohmann_json::nlohmann_json)
  set(deps "")
  foreach(dep IN LISTS DANCENET_MODULE_DEPS_${mod})
    if(dep STREQUAL "PUBLIC" OR dep STREQUAL "PRIVATE")
      list(APPEND deps ${dep})
    elseif(mod STREQUAL "capi")
      list(APPEND deps $<BUILD_INTERFACE:dancenet_${dep}>)  # in the library itself, not a dependency of its package
    else()
      list(APPEND deps dancenet_${dep})
    endif()
  endforeach()
  if(deps)
    target_link_libraries(dancenet_${mod} ${deps})
  endif()
  target_compile_definitions(dancenet_${mod} ${scope} DANCENET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(mod STREQUAL "export" AND FFMPEG_FOUND)  # the video writer and its tests (export/video.hpp)
    target_compile_definitions(dancenet_export PUBLIC DANCENET_FFMPEG)
  endif()
  if(NOT mod STREQUAL "capi")
    list(APPEND DANCENET_LIBS dancenet_${mod})
  endif()
endforeach()

# Data-parallel training (train/ranks.hpp) over MPI, when CMake finds it (Debian:
# libopenmpi-dev, which tools/setup installs); without it `dancenet train` is one process,
# as before, and the MPI tests say they are skipped.
option(DANCENET_MPI "Data-parallel training over MPI when MPI is found" ON)
if(DANCENET_MPI)
  set(MPI_CXX_SKIP_MPICXX ON)  # the C API only; MPI's C++ bindings are deprecated
  find_package(MPI COMPONENTS CXX)
endif()
if(DANCENET_MPI AND MPI_CXX_FOUND)
  target_sources(dancenet_train PRIVATE ${PROJECT_SOURCE_DIR}/src/train/mpi/mpi_ranks.cpp)
  target_link_libraries(dancenet_train PRIVATE MPI::MPI_CXX)
  target_compile_definitions(dancenet_train PRIVATE DANCENET_MPI)
endif()

# Where an installed tree keeps share/dancenet relative to its bin/ and lib/ folders (the
# default GNU layout: ../share/dancenet), so core::resource_path finds it wherever the tree
# is installed (cmake --install --prefix P) or moved.
file(RELATIVE_PATH DANCENET_BIN_TO_SHARE ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DATADIR}/dancenet)
file(RELATIVE_PATH DANCENET_LIB_TO_SHARE ${CMAKE_INSTALL_FULL_LIBDIR} ${CMAKE_INSTALL_FULL_DATADIR}/dancenet)
set_source_files_properties(${PROJECT_SOURCE_DIR}/src/core/resources.cpp PROPERTIES COMPILE_DEFINITIONS
  "DANCENET_BIN_TO_SHARE=\"${DANCENET_BIN_TO_SHARE}\";DANCENET_LIB_TO_SHARE=\"${DANCENET_LIB_TO_SHARE}\"")

# The modules libdancenet holds: the capi module's dependencies, transitively (core audio
# motion model data eval export generate). Their public headers are the C++ API it installs.
set(DANCENET_LIBRARY_MODULES "")
set(pending capi)
while(pending)
  list(POP_FRONT pending m)
  foreach(dep IN LISTS DANCENET_MODULE_DEPS_${m})
    if(NOT dep MATCHES "^(PUBLIC|PRIVATE)$" AND NOT dep IN_LIST DANCENET_LIBRARY_MODULES)
      list(APPEND DANCENET_LIBRARY_MODULES ${dep})
      list(APPEND pending ${dep})
    endif()
  endforeach()
endwhile()

# libdancenet: the capi module and every object of the modules it holds (all of them, not
# only those the C API calls: they are the C++ API). Shared: soname libdancenet.so.MAJOR,
# exporting what the version script src/capi/exports.map names (the C API and namespace
# dancenet; libstdc++'s template instantiations and everything else stay local). Static: one
# archive, its users linking the modules' external libraries (the package's imported target
# and dancenet.pc's Libs.private carry them).
# A C++ caller's Eigen types must have the library's layout (Eigen's alignment follows the
# instruction set), so the package passes -march=native on when the library was built so.
if(TARGET dancenet_capi)
  set_target_properties(dancenet_capi PROPERTIES OUTPUT_NAME dancenet EXPORT_NAME dancenet)
  target_compile_definitions(dancenet_capi PRIVATE DANCENET_BUILDING_LIBRARY DANCENET_VERSION="${PROJECT_VERSION}")
  target_link_libraries(dancenet_capi INTERFACE Eigen3::Eigen nlohmann_json::nlohmann_json)
  target_compile_features(dancenet_capi INTERFACE cxx_std_20)  # the C++ API's headers
  if(DANCENET_NATIVE)
    target_compile_options(dancenet_capi INTERFACE $<$<COMPILE_LANGUAGE:CXX>:-march=native>)
  endif()
  set(DANCENET_LIBRARY_EXTERNALS "")
  foreach(m IN LISTS DANCENET_LIBRARY_MODULES)
    target_sources(dancenet_capi PRIVATE $<TARGET_OBJECTS:dancenet_${m}>)
    list(APPEND DANCENET_LIBRARY_EXTERNALS ${DANCENET_EXTERNAL_${m}})
  endforeach()
  list(REMOVE_DUPLICATES DANCENET_LIBRARY_EXTERNALS)
  target_link_libraries(dancenet_capi PRIVATE ${DANCENET_LIBRARY_EXTERNALS})
  if(NOT DANCENET_STATIC)
    set_target_properties(dancenet_capi PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
    set(exports ${PROJECT_SOURCE_DIR}/src/capi/exports.map)
    target_link_options(dancenet_capi PRIVATE "LINKER:--version-script=${exports}" "LINKER:--no-undefined")
    set_property(TARGET dancenet_capi APPEND PROPERTY LINK_DEPENDS ${exports})
  endif()
endif()

# ---- the command-line binary ----------------------------------------------------------
# CLI sources are compiled straight into the executable (not a static library), so each
# subcommand file's self-registration object is always linked in.
file(GLOB cli_srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(dancenet ${cli_srcs})
target_include_directories(dancenet PRIVATE ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/src
                           ${CLI11_INCLUDE_DIR} ${TINYGLTF_INCLUDE_DIR})
target_link_libraries(dancenet PRIVATE ${DANCENET_LIBS})

# ---- install: cmake --install build --prefix P ----------------------------------------
# P/bin/dancenet, P/lib/libdancenet.so (+ soname link; libdancenet.a with DANCENET_STATIC),
# P/include/dancenet/dancenet.h and the C++ API's headers (include/dancenet/<module>/ of the
# library's modules), the files the program reads under P/share/dancenet
# (core::resource_path), a CMake package (find_package(DanceNet) → DanceNet::dancenet) and
# P/lib/pkgconfig/dancenet.pc. Two components: `program` (bin/dancenet) and `library`
# (everything else), e.g. `cmake --install build --component library` without the program.
include(CMakePackageConfigHelpers)
set(CMAKE_INSTALL_DEFAULT_COMPONENT_NAME library)
install(TARGETS dancenet RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT program)
install(TARGETS dancenet_capi EXPORT DanceNetTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES ${PROJECT_SOURCE_DIR}/include/dancenet/dancenet.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/dancenet)
foreach(m IN LISTS DANCENET_LIBRARY_MODULES)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/dancenet/${m} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/dancenet)
endforeach()
install(FILES ${PROJECT_SOURCE_DIR}/data/default_model.safetensors ${PROJECT_SOURCE_DIR}/data/smpl_skeleton.json
        DESTINATION ${CMAKE_INSTALL_DATADIR}/dancenet/data)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/mocap DESTINATION ${CMAKE_INSTALL_DATADIR}/dancenet/data)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/configs DESTINATION ${CMAKE_INSTALL_DATADIR}/dancenet)
# The web player's page and script, and the three.js modules it inlines (npm, installed by
# tools/setup; at the same path below share/dancenet; without them .html output says so).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/player DESTINATION ${CMAKE_INSTALL_DATADIR}/dancenet/data)
set(three_dir tools/consumers/node_modules/three)
foreach(f package.json build/three.module.js build/three.core.js examples/jsm/loaders/GLTFLoader.js
          examples/jsm/controls/OrbitControls.js examples/jsm/utils/BufferGeometryUtils.js examples/jsm/utils/SkeletonUtils.js)
  get_filename_component(sub ${f} DIRECTORY)
  install(FILES ${PROJECT_SOURCE_DIR}/${three_dir}/${f} DESTINATION ${CMAKE_INSTALL_DATADIR}/dancenet/${three_dir}/${sub} OPTIONAL)
endforeach()
set(DANCENET_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/DanceNet)
install(EXPORT DanceNetTargets NAMESPACE DanceNet:: DESTINATION ${DANCENET_CMAKE_DIR})
set(DANCENET_PC_FFMPEG "")  # the FFmpeg libraries a static libdancenet's users link, when it has video
if(FFMPEG_FOUND)
  set(DANCENET_PC_FFMPEG "FFMPEG;libavcodec;libavformat;libswscale;libavutil")
endif()
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/DanceNetConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/DanceNetConfig.cmake INSTALL_DESTINATION ${DANCENET_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/DanceNetConfigVersion.cmake COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/DanceNetConfig.cmake ${PROJECT_BINARY_DIR}/DanceNetConfigVersion.cmake
        DESTINATION ${DANCENET_CMAKE_DIR})
# dancenet.pc names its prefix relative to its own folder (${pcfiledir}), so it is right for
# any --prefix given at install time.
file(RELATIVE_PATH DANCENET_PC_TO_PREFIX ${CMAKE_INSTALL_FULL_LIBDIR}/pkgconfig ${CMAKE_INSTALL_PREFIX})
# A static libdancenet's users link its dependencies: `pkg-config --static` adds Libs.private,
# each dependency's own link flags (its shared library, which carries its own dependencies).
# Not Requires.private: `--static` would then expand Debian's FFmpeg .pc files into some sixty
# libraries (x264, va, OpenCL, ...) whose -dev packages are not installed, and fail to link.
set(DANCENET_PC_LIBS_PRIVATE "")
if(DANCENET_STATIC)
  set(pc_flags "")
  foreach(pkg SNDFILE OGG SOXR KISSFFT FFMPEG)
    list(APPEND pc_flags ${${pkg}_LDFLAGS})
  endforeach()
  list(APPEND pc_flags -ltinygltf -lz ${OpenMP_CXX_FLAGS} -lstdc++ -lm)
  list(REMOVE_DUPLICATES pc_flags)
  list(JOIN pc_flags " " pc_flags)
  set(DANCENET_PC_LIBS_PRIVATE "Libs.private: ${pc_flags}")
endif()
configure_file(${PROJECT_SOURCE_DIR}/cmake/dancenet.pc.in ${PROJECT_BINARY_DIR}/dancenet.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/dancenet.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# ---- the Python module: import dancenet (src/python), when pybind11 is installed -----------
# (tools/setup --tests installs pybind11-dev; a build without it has no module, as before.)
# A layer over libdancenet's C API, so it carries the same dances and messages.
option(DANCENET_PYTHON "Build the Python module when pybind11 is found" ON)
if(DANCENET_PYTHON)
  find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
  if(Python3_FOUND)
    find_package(pybind11 CONFIG QUIET)
  endif()
endif()
# In a sanitizer build too: Python itself is not instrumented, so whoever imports the module
# must load the sanitizer runtimes first, before the interpreter starts (LD_PRELOAD; the
# pytest test and the install test do: DANCENET_PYTHON_PRELOAD).
if(DANCENET_PYTHON AND pybind11_FOUND)
  pybind11_add_module(dancenet_python NO_EXTRAS ${PROJECT_SOURCE_DIR}/src/python/module.cpp)  # NO_EXTRAS: no LTO
  set_target_properties(dancenet_python PROPERTIES OUTPUT_NAME dancenet
                        LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
  target_link_libraries(dancenet_python PRIVATE dancenet_capi)
  set(DANCENET_PYTHON_DIR ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages CACHE STRING
      "Where cmake --install puts the Python module, relative to the prefix")
  file(RELATIVE_PATH python_to_lib ${CMAKE_INSTALL_PREFIX}/${DANCENET_PYTHON_DIR} ${CMAKE_INSTALL_FULL_LIBDIR})
  set_target_properties(dancenet_python PROPERTIES INSTALL_RPATH "$ORIGIN/${python_to_lib}")
  install(TARGETS dancenet_python LIBRARY DESTINATION ${DANCENET_PYTHON_DIR})
  set(DANCENET_PYTHON_PRELOAD "")  # what `python3` needs preloaded to import this module
  if(DANCENET_SANITIZE)
    foreach(runtime libasan.so libubsan.so)
      execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=${runtime} OUTPUT_VARIABLE path
                      OUTPUT_STRIP_TRAILING_WHITESPACE)
      list(APPEND DANCENET_PYTHON_PRELOAD ${path})
    endforeach()
    list(JOIN DANCENET_PYTHON_PRELOAD ":" DANCENET_PYTHON_PRELOAD)
  endif()
endif()

# ---- tests ----------------------------------------------------------------------------
if(DANCENET_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  foreach(mod IN LISTS DANCENET_MODULES ITEMS e2e)
    file(GLOB tsrcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/${mod}/*.cpp)
    if(mod STREQUAL "capi" AND DANCENET_STATIC)  # these two examine the shared library and its install
      list(FILTER tsrcs EXCLUDE REGEX "/(symbols|install)_test\\.cpp$")
    endif()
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
    if(mod STREQUAL "train" AND DANCENET_MPI AND MPI_CXX_FOUND)  # the multi-rank tests start mpirun
      target_compile_definitions(test_train PRIVATE DANCENET_MPIEXEC="${MPIEXEC_EXECUTABLE}")
    endif()
    add_dependencies(test_${mod} dancenet)
    if(mod STREQUAL "capi")  # the C API's tests call the shared library, as its users do
      # Programs built against a sanitized libdancenet must load the sanitizer runtimes first.
      set(consumer_flags "")
      if(DANCENET_SANITIZE)
        set(consumer_flags "-fsanitize=address,undefined")
      endif()
      target_link_libraries(test_capi PRIVATE dancenet_capi)
      target_compile_definitions(test_capi PRIVATE DANCENET_BUILD_DIR="${PROJECT_BINARY_DIR}"
        DANCENET_LIBRARY="$<TARGET_FILE:dancenet_capi>" DANCENET_PROJECT_VERSION="${PROJECT_VERSION}"
        DANCENET_INSTALL_LIBDIR="${CMAKE_INSTALL_LIBDIR}" DANCENET_CMAKE="${CMAKE_COMMAND}"
        DANCENET_C_COMPILER="${CMAKE_C_COMPILER}" DANCENET_PKG_CONFIG="${PKG_CONFIG_EXECUTABLE}"
        DANCENET_CONSUMER_FLAGS="${consumer_flags}"
        DANCENET_CXX_COMPILER="${CMAKE_CXX_COMPILER}"
        # The static tree the install test builds: this build's compilers and code options.
        DANCENET_STATIC_CONFIGURE="-DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE} -DDANCENET_NATIVE=${DANCENET_NATIVE} -DDANCENET_SANITIZE=${DANCENET_SANITIZE} -DCMAKE_C_COMPILER=${CMAKE_C_COMPILER} -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}")
      if(TARGET dancenet_python)  # the install test imports the installed module too
        set(python_command "'${Python3_EXECUTABLE}'")
        if(DANCENET_PYTHON_PRELOAD)
          set(python_command "LD_PRELOAD='${DANCENET_PYTHON_PRELOAD}' ASAN_OPTIONS=detect_leaks=0 ${python_command}")
        endif()
        target_compile_definitions(test_capi PRIVATE "DANCENET_PYTHON=\"${python_command}\""
          DANCENET_PYTHON_DIR="${DANCENET_PYTHON_DIR}")
      endif()
    endif()
    if(mod STREQUAL "train")  # the multi-process tests (MpiTraining.*, 2 ranks each) have a label of their own
      gtest_discover_tests(test_train DISCOVERY_TIMEOUT 60 TEST_FILTER "-MpiTraining.*" PROPERTIES LABELS train)
      gtest_discover_tests(test_train DISCOVERY_TIMEOUT 60 TEST_FILTER "MpiTraining.*" PROPERTIES LABELS mpi PROCESSORS 2)
    elseif(mod STREQUAL "capi")
      # StaticInstall builds a static libdancenet from scratch (minutes): one ctest test, so its
      # tests share that build, labelled slow (ctest -LE slow leaves it out).
      gtest_discover_tests(test_capi DISCOVERY_TIMEOUT 60 TEST_FILTER "-StaticInstall.*" PROPERTIES LABELS capi)
      if(NOT DANCENET_STATIC)
        add_test(NAME capi.StaticInstall COMMAND test_capi --gtest_filter=StaticInstall.*)
        set_tests_properties(capi.StaticInstall PROPERTIES LABELS "capi;slow" TIMEOUT 3600)
      endif()
    else()
      gtest_discover_tests(test_${mod} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${mod})
    endif()
  endforeach()
endif()

# pytest tests of the Python module (tests/python), run by ctest like the others. In a
# sanitizer build the interpreter starts with the compiler's ASan and UBSan runtimes preloaded
# (DANCENET_PYTHON_PRELOAD) and LeakSanitizer off: CPython keeps its interned objects to the
# end by design, which LSan would report as leaks of every run.
if(DANCENET_TESTS AND TARGET dancenet_python)
  set(python_env "PYTHONPATH=${PROJECT_BINARY_DIR}/python;DANCENET_BINARY=$<TARGET_FILE:dancenet>;DANCENET_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  if(DANCENET_PYTHON_PRELOAD)
    list(APPEND python_env "LD_PRELOAD=${DANCENET_PYTHON_PRELOAD}" "ASAN_OPTIONS=detect_leaks=0")
  endif()
  add_test(NAME python.pytest COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
           ${PROJECT_SOURCE_DIR}/tests/python)
  set_tests_properties(python.pytest PROPERTIES LABELS python ENVIRONMENT "${python_env}")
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
