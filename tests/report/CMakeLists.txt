# Tests of umbra::report.
umbra_add_test(replay_html LIBS umbra::report)
umbra_add_test(svg_figure LIBS umbra::report)
