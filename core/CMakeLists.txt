# demefg_core: the kernels. Headers are included by their sub-directory
# ("dem/scene.hpp", "geometry/vec.hpp"), with core/ as the include root.
file(GLOB_RECURSE DEMEFG_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(demefg_core STATIC ${DEMEFG_CORE_SOURCES})
target_include_directories(demefg_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(demefg_core SYSTEM PUBLIC ${CHOLMOD_INCLUDE_DIR} ${SPECTRA_INCLUDE_DIR})
target_link_libraries(demefg_core PUBLIC Eigen3::Eigen ${CHOLMOD_LIBRARY} PRIVATE OpenMP::OpenMP_CXX)
