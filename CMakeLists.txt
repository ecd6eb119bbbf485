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

include(CheckLanguage)
check_language(CUDA)
if(CMAKE_CUDA_COMPILER)
  enable_language(CUDA)
  set(SPHFLUME_CUDA ON)
endif()

add_subdirectory(core)

if(SPHFLUME_PLUGIN)
  find_package(ParaView QUIET COMPONENTS RemotingCore RemotingServerManager VTKExtensionsCore)
  if(ParaView_FOUND AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/plugin/CMakeLists.txt)
    add_subdirectory(filters)
    add_subdirectory(plugin)
  endif()
endif()

if(SPHFLUME_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
