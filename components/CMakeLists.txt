# One folder per component; each builds build/components/NAME.so with diddy_add_component().
add_subdirectory(command_log)
