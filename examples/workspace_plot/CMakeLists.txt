# workspace_plot: the PUMA's workspace and the tool's path drawn with the Graph unit while the
# simulated arm moves (uses crt, graph, roopl), by add_roopl_program().
add_roopl_program(workspace_plot SOURCES workspace_plot.pas)
