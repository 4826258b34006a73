# demefg_oracles: independent reference solutions, one folder per topic (common/, contact/,
# integrators/, asperity/, beam/, granular/ -- the dumbbell impact of clumps among them), every
# .cpp found by the glob below, linking only Eigen, GSL and SUNDIALS; and
# demefg_exact_geometry: CGAL exact predicates and MPFR constructions for contact detection
# (exact_geometry/), its own target so that CGAL's compile cost and libraries stay there.
#
# Both are included from the project root ("oracles/contact/contact_ode.hpp"), a root that
# also holds core/. So the include path alone cannot keep the kernel out: the check below
# resolves every #include of every file here -- against the including file's folder and the
# project root -- and fails the configure step if any resolves to a file under core/, by
# whatever spelling ("core/dem/solver.hpp", "../../core/...", an absolute path). Folder names
# are not tested: oracles/ may have a geometry/ or beam/ of its own.
set(_core_dir ${PROJECT_SOURCE_DIR}/core)
file(GLOB_RECURSE _oracle_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)
foreach(f IN LISTS _oracle_files)
  get_filename_component(_dir ${f} DIRECTORY)
  file(STRINGS ${f} _includes REGEX "^[ \t]*#[ \t]*include")
  foreach(line IN LISTS _includes)
    string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*[\"<]([^\">]+)[\">].*$" "\\1" _name "${line}")
    foreach(_root IN ITEMS ${_dir} ${PROJECT_SOURCE_DIR} ${_core_dir})
      if(IS_ABSOLUTE "${_name}")
        set(_candidate "${_name}")
      else()
        set(_candidate "${_root}/${_name}")
      endif()
      if(EXISTS "${_candidate}")
        file(REAL_PATH "${_candidate}" _resolved)
        file(RELATIVE_PATH _rel ${_core_dir} ${_resolved})
        if(NOT _rel MATCHES "^\\.\\./")
          message(FATAL_ERROR "oracles must not include the kernel: ${f}: ${line} "
                              "resolves to ${_resolved}")
        endif()
      endif()
    endforeach()
  endforeach()
endforeach()

file(GLOB_RECURSE DEMEFG_ORACLE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER DEMEFG_ORACLE_SOURCES EXCLUDE REGEX "/exact_geometry/")
add_library(demefg_oracles STATIC ${DEMEFG_ORACLE_SOURCES})
target_include_directories(demefg_oracles PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(demefg_oracles PUBLIC Eigen3::Eigen GSL::gsl
                      SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared)

# CGAL (with GMP and MPFR): the only target that includes CGAL.
file(GLOB DEMEFG_EXACT_GEOMETRY_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/exact_geometry/*.cpp)
add_library(demefg_exact_geometry STATIC ${DEMEFG_EXACT_GEOMETRY_SOURCES})
target_include_directories(demefg_exact_geometry PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(demefg_exact_geometry PUBLIC Eigen3::Eigen PRIVATE CGAL::CGAL)
