# PNG figures through gnuplot (host only; Debian package gnuplot-nox at run time).
add_library(gnc_plot STATIC src/plot.cpp src/gnuplot_script.cpp)
target_include_directories(gnc_plot PUBLIC include PRIVATE src)
set_property(GLOBAL APPEND PROPERTY GNC_CLI_LIBS gnc_plot)
