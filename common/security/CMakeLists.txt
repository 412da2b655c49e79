# despin_security: the DDS Security files of one process (deploy/security/make-pki.sh's layout)
# and their check at start with OpenSSL, shared by the Fast DDS and the Cyclone DDS side.
find_package(OpenSSL REQUIRED)
add_library(despin_security STATIC identity_files.cpp default_pki.cpp guid_prefix.cpp)
target_include_directories(despin_security PUBLIC ${DESPIN_SOURCE_DIR}/common)
target_link_libraries(despin_security PRIVATE OpenSSL::Crypto despin_warnings)
