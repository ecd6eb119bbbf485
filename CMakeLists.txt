cmake_minimum_required(VERSION 3.20)
project(sphflume VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(SPHFLUME_NATIVE "Tune the CPU backend for this machine's processor" ON)
option(SPHFLUME_PLUGIN "Build the ParaView plugin and filters when ParaView is found" ON)
option(SPHFLUME_TESTS "Build the tests" ON)
option(SPHFLUME_WITH_CUDA "Build the CUDA backend when nvcc is found (OFF: a CPU-only build, much faster to compile)" ON)

if(SPHFLUME_WITH_CUDA)
  include(CheckLanguage)
  check_language(CUDA)
  if(CMAKE_CUDA_COMPILER)
    enable_language(CUDA)
    set(SPHFLUME_CUDA ON)
  endif()
endif()

add_subdirectory(core)

if(SPHFLUME_PLUGIN)
  # Debian's paraview-dev config needs these headers from other -dev packages; without them
  # find_package(ParaView) fails hard, so look first and say what to install.
  set(sphflume_pv_missing)
  foreach(pair "double-conversion/double-conversion.h:libdouble-conversion-dev" "lzma.h:liblzma-dev"
               "expat.h:libexpat1-dev" "zlib.h:zlib1g-dev" "mpi.h:libopenmpi-dev")
    string(REPLACE ":" ";" pair "${pair}")
    list(GET pair 0 header)
    list(GET pair 1 package)
    string(MAKE_C_IDENTIFIER "SPHFLUME_HAVE_${header}" var)
    find_path(${var} ${header} PATHS /usr/include /usr/lib/x86_64-linux-gnu/openmpi/include)
    if(NOT ${var})
      list(APPEND sphflume_pv_missing ${package})
    endif()
  endforeach()
endif()
if(SPHFLUME_PLUGIN AND sphflume_pv_missing AND EXISTS /usr/lib/x86_64-linux-gnu/cmake/paraview-5.11)
  message(WARNING "sph-flume: not building the ParaView plugin: install ${sphflume_pv_missing}")
elseif(SPHFLUME_PLUGIN)
  # Debian's ParaView is built with MPI: its VTK::mpi target names MPI::MPI_C, which must
  # exist before anything links ParaView (libopenmpi-dev).
  enable_language(C)
  find_package(MPI QUIET COMPONENTS C)
  # With components: a bare find_package(ParaView) probes for Qt5 on Debian's paraview-dev.
  find_package(ParaView QUIET COMPONENTS RemotingCore RemotingServerManager VTKExtensionsCore)
  if(ParaView_FOUND)
    include(GNUInstallDirs)
    # plugin/paraview.plugin describes the SPHFlume plugin; plugin/CMakeLists.txt builds it
    # with the VTK modules plugin/source (the SPH Flume source) and filters/.
    # The library lands in build/lib/paraview-5.11/plugins/SPHFlume/SPHFlume.so.
    set(_paraview_plugin_default_SPHFlume ON)
    paraview_plugin_scan(
      PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/plugin/paraview.plugin"
      PROVIDES_PLUGINS sphflume_plugins
      REQUIRES_MODULES sphflume_plugin_modules)
    foreach(module IN LISTS sphflume_plugin_modules)
      if(NOT TARGET "${module}")
        message(FATAL_ERROR "ParaView lacks the module ${module} that the SPHFlume plugin needs")
      endif()
    endforeach()
    # A plugin is a shared library (its VTK modules are static inside it).
    set(sphflume_shared_libs_saved ${BUILD_SHARED_LIBS})
    set(BUILD_SHARED_LIBS ON)
    paraview_plugin_build(
      RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
      LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
      LIBRARY_SUBDIRECTORY "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins"
      PLUGINS ${sphflume_plugins})
    set(BUILD_SHARED_LIBS ${sphflume_shared_libs_saved})
    message(STATUS "sph-flume: building the SPHFlume ParaView plugin (ParaView ${ParaView_VERSION})")
  endif()
endif()

if(SPHFLUME_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
