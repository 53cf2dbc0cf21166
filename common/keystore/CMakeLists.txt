# usv_keystore: SROS2-style DDS Security keystores (CA, governance, enclaves with
# permissions from usv_dds's enclave table), made with OpenSSL's libcrypto.
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
add_library(usv_keystore STATIC src/keystore.cpp)
target_include_directories(usv_keystore PUBLIC include)
target_link_libraries(usv_keystore PUBLIC usv_dds PRIVATE OpenSSL::Crypto)
