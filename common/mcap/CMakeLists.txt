# despin_mcap: MCAP writer (chunked, zstd or none, indexes, statistics, summary), reader
# with full verification, recovery of truncated files, size/duration splitting, and the
# omgidl schemas of idl/despin.idl embedded at configure time.
find_package(ZLIB REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)

set(_idl ${DESPIN_SOURCE_DIR}/idl/despin.idl)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_idl})
file(READ ${_idl} DESPIN_IDL_TEXT)
configure_file(despin_idl_text.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/despin_idl_text.hpp @ONLY)

add_library(despin_mcap STATIC
  despin_schemas.cpp
  reader.cpp
  chunk_decompress.cpp
  data_crc.cpp
  records.cpp
  recover.cpp
  sink.cpp
  split_writer.cpp
  writer.cpp
)
target_include_directories(despin_mcap PUBLIC ${DESPIN_SOURCE_DIR}/common
                           PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(despin_mcap PUBLIC ZLIB::ZLIB PkgConfig::ZSTD PRIVATE despin_topology despin_warnings)
