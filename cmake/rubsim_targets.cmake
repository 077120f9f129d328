# rubsim_stage_header(<header> <stage>): a symbolic link <stage>/<folder>/<name> to the header
# <source root>/<folder>/<name>.
function(rubsim_stage_header h stage)
  file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${h})
  get_filename_component(folder ${rel} DIRECTORY)
  file(MAKE_DIRECTORY ${stage}/${folder})
  if(NOT EXISTS ${stage}/${rel})
    file(CREATE_LINK ${h} ${stage}/${rel} SYMBOLIC)
  endif()
endfunction()

# rubsim_add_library(): one library target per layer folder, with its usage requirements on the
# target (docs/decisions/0008-layers.md).
#
#   rubsim_add_library(<name> EXPORT <export-name> HEADERS <folder or header>... [INTERFACE]
#                      [PRIVATE_HEADERS <header>...] [SOURCES <file>...]
#                      [PUBLIC <target>...] [PRIVATE <target>...])
#
# - <name> (rubsim_engine, ...) is the build-tree name, rubsim::<export-name> its alias and its
#   name in the installed package.
# - HEADERS: the folders (relative to the source root, not recursive) or single headers the
#   target owns. They are staged in the build tree as symbolic links under
#   include/<name>/<folder>/, and that directory is the target's only include directory, so
#   that a source sees its own headers and those of the targets it links, and a header of a
#   higher layer is "not found" at compile time. Installed to include/rubsim/<folder>/.
# - PRIVATE_HEADERS: headers of those folders that are the target's own (staged for its sources
#   only, not installed).
# - Every library links rubsim_base (the lowest layer: EIGEN_RUNTIME_NO_MALLOC and the shared
#   helpers) publicly and the warning flags (rubsim_flags) privately, in the build tree only.
# - With the Python package (RUBSIM_PYTHON), the libraries are linked into its extension module,
#   a shared object, and so are position-independent; -fno-semantic-interposition lets the
#   compiler keep inlining and calling the libraries' own functions directly, as without -fPIC.
function(rubsim_add_library name)
  cmake_parse_arguments(ARG "INTERFACE" "EXPORT" "HEADERS;PRIVATE_HEADERS;SOURCES;PUBLIC;PRIVATE" ${ARGN})
  if(ARG_INTERFACE)
    add_library(${name} INTERFACE)
    set(scope INTERFACE)
  else()
    add_library(${name} ${ARG_SOURCES})
    set(scope PUBLIC)
  endif()
  add_library(rubsim::${ARG_EXPORT} ALIAS ${name})
  set_target_properties(${name} PROPERTIES EXPORT_NAME ${ARG_EXPORT})
  set(stage ${CMAKE_BINARY_DIR}/include/${name})
  set(private_stage ${CMAKE_BINARY_DIR}/include/${name}_private)
  set(private_headers)
  foreach(h IN LISTS ARG_PRIVATE_HEADERS)
    list(APPEND private_headers ${PROJECT_SOURCE_DIR}/${h})
    rubsim_stage_header(${PROJECT_SOURCE_DIR}/${h} ${private_stage})
  endforeach()
  foreach(entry IN LISTS ARG_HEADERS)
    if(entry MATCHES "\\.h$")
      set(headers ${PROJECT_SOURCE_DIR}/${entry})
    else()
      file(GLOB headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${entry}/*.h)
    endif()
    if(private_headers)
      list(REMOVE_ITEM headers ${private_headers})
    endif()
    foreach(h IN LISTS headers)
      rubsim_stage_header(${h} ${stage})
      file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${h})
      get_filename_component(folder ${rel} DIRECTORY)
      install(FILES ${h} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/rubsim/${folder} COMPONENT devel)
    endforeach()
  endforeach()
  if(private_headers)
    target_include_directories(${name} PRIVATE ${private_stage})
  endif()
  target_include_directories(${name} ${scope} $<BUILD_INTERFACE:${stage}>
                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/rubsim>)
  if(NOT name STREQUAL "rubsim_base")
    target_link_libraries(${name} ${scope} rubsim_base)
  endif()
  if(ARG_PUBLIC)
    target_link_libraries(${name} ${scope} ${ARG_PUBLIC})
  endif()
  if(NOT ARG_INTERFACE)
    target_link_libraries(${name} PRIVATE $<BUILD_INTERFACE:rubsim_flags> ${ARG_PRIVATE})
    if(RUBSIM_PYTHON)
      set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
      target_compile_options(${name} PRIVATE -fno-semantic-interposition)
    endif()
  endif()
  install(TARGETS ${name} EXPORT rubsimTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT devel
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT runtime
          RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
  set_property(GLOBAL APPEND PROPERTY RUBSIM_LIBRARIES ${name})
endfunction()
