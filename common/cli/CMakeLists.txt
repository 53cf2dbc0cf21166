# usv_cli: command-line parsing shared by the `usv` verbs and the node mains, with
# errors that name the option and the value, and a generated --help.
add_library(usv_cli STATIC src/args.cpp src/progress.cpp)
target_include_directories(usv_cli PUBLIC include)
