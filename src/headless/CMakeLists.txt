# gimbal-render: the headless shell. OSMesa provides the context and every GL
# function (through OSMesaGetProcAddress); libGL must not be linked here.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
add_executable(gimbal-render main.cpp osmesa_context.cpp video.cpp)
target_link_libraries(gimbal-render PRIVATE gimbal_render gimbal_scene PkgConfig::OSMESA)
gimbal_warnings(gimbal-render)
install(TARGETS gimbal-render)
