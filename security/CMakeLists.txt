# umbra::security: the keystore behind `umbra keys` (a P-256 CA, per-role
# identities, signed governance and permissions, a CRL) and the file layout the
# runtime reads with --secure. OpenSSL only: no DDS.
find_package(OpenSSL 3.0 REQUIRED)
add_library(umbra_security
  src/documents.cc
  src/keystore.cc
  src/keystore_check.cc
  src/openssl_util.cc
)
add_library(umbra::security ALIAS umbra_security)
target_include_directories(umbra_security PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(umbra_security PRIVATE umbra::core OpenSSL::Crypto)
