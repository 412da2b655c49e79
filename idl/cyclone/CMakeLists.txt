# despin_idl_cyclone: the Cyclone DDS (idlc, C) types of idl/despin.idl for the ground
# segment, generated at build time. Consumers include "despin.h" from the Cyclone output
# directory (distinct from the Fast DDS despin.h: never link both into one target's
# include path).
find_package(CycloneDDS REQUIRED)
find_program(IDLC_EXECUTABLE idlc REQUIRED)
set(_idl ${CMAKE_CURRENT_SOURCE_DIR}/../despin.idl)
set(_out ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_command(
  OUTPUT ${_out}/despin.c ${_out}/despin.h
  COMMAND ${CMAKE_COMMAND} -E make_directory ${_out}
  COMMAND ${IDLC_EXECUTABLE} -o ${_out} ${_idl}
  DEPENDS ${_idl}
  COMMENT "idlc: despin.idl -> Cyclone DDS C types"
  VERBATIM)
add_library(despin_idl_cyclone STATIC ${_out}/despin.c)
set_source_files_properties(${_out}/despin.c PROPERTIES COMPILE_OPTIONS "-w")
target_include_directories(despin_idl_cyclone SYSTEM PUBLIC ${_out})
target_link_libraries(despin_idl_cyclone PUBLIC CycloneDDS::ddsc)
