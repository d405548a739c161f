add_library(corvid_common diagnostics.cpp args.cpp)
target_include_directories(corvid_common PUBLIC ${CORVID_SOURCE_DIR} ${CORVID_SOURCE_DIR}/src)
