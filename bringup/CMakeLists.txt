add_subdirectory(launcher)
add_subdirectory(keystore)
