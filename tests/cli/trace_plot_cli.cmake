# gap8sim trace plot of two traces (issue 12 section 3): --side-by-side (two panels, one power axis, each
# titled from its file and comment) and --overlay of traces of different rates and durations.
set(sim $<TARGET_FILE:gap8sim>)
set(dir ${CMAKE_CURRENT_BINARY_DIR}/trace_plot)
file(MAKE_DIRECTORY ${dir})

# Two traces: 1 kSps for 3 s, and 4 kSps for 0.75 s with other layers (both written by trace synth).
add_test(NAME cli.trace_plot.setup
         COMMAND sh -c "\"$0\" trace synth \"$1/a.rld\" --layers conv1,dw2,fc3 && \"$0\" trace synth \"$1/b.rld\" --rate 4000 --samples 3000 --layers x1,x2"
                 ${sim} ${dir})
set_tests_properties(cli.trace_plot.setup PROPERTIES FIXTURES_SETUP trace_plot LABELS cli)

function(trace_plot_test name)
  gap8_cli_expect(${name} ${ARGN})
  set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED trace_plot)
endfunction()

# Side by side: two plot boxes, A left and B right, each panel titled by its file and its comment, the
# power axis named once, A's layers and B's.
trace_plot_test(cli.trace_plot.side_by_side EXIT 0
                MATCH "<svg [^>]*width=\"1440\".*clipPath id=\"plot-area-0\".*>trace_plot/a\\.rld</text>.*>gap8sim synthetic trace</text>.*data-name=\"fc3\".*>power \\(mW\\)</text>.*clipPath id=\"plot-area-1\".*>trace_plot/b\\.rld</text>.*data-name=\"x2\""
                NO_MATCH "power \\(mW\\).*power \\(mW\\)"
                COMMAND sh -c "\"$0\" trace plot \"$1/a.rld\" --side-by-side \"$1/b.rld\" -o \"$1/ab.svg\" && cat \"$1/ab.svg\""
                        ${sim} ${dir})
# Both options at once: a usage error, exit 2, nothing written.
trace_plot_test(cli.trace_plot.both_modes EXIT 2 MATCH "--overlay and --side-by-side: give one of them"
                COMMAND ${sim} trace plot ${dir}/a.rld --overlay ${dir}/b.rld --side-by-side ${dir}/b.rld
                        -o ${dir}/both.svg)
# A side-by-side input that does not open is an error naming it (exit 2), and no SVG is left.
trace_plot_test(cli.trace_plot.side_missing EXIT 2 MATCH "no_such\\.rld: cannot open"
                COMMAND ${sim} trace plot ${dir}/a.rld --side-by-side ${dir}/no_such.rld -o ${dir}/missing.svg)
# Overlay of a 1 kSps 3 s trace and a 4 kSps 0.75 s one: both drawn, the second dashed, on one time axis.
trace_plot_test(cli.trace_plot.overlay_rates EXIT 0
                MATCH ">trace_plot/a\\.rld vs trace_plot/b\\.rld</text>.*stroke-dasharray.*>total power \\(trace_plot/b\\.rld\\)</text>"
                COMMAND sh -c "\"$0\" trace plot \"$1/a.rld\" --overlay \"$1/b.rld\" -o \"$1/ab_overlay.svg\" && cat \"$1/ab_overlay.svg\""
                        ${sim} ${dir})

# The figure options (issue section 2): --title "" draws no title; numbers from 0 and the key's time,
# energy and power; --width column; PDF by extension or --format.
trace_plot_test(cli.trace_plot.empty_title EXIT 0
                MATCH "data-number=\"0\">0 conv1 [0-9.]+ s, [0-9.]+ [^ ]+J, [0-9.]+ mW</text>"
                NO_MATCH "font-weight=\"bold\""
                COMMAND sh -c "\"$0\" trace plot \"$1/a.rld\" --title \"\" -o \"$1/untitled.svg\" && cat \"$1/untitled.svg\""
                        ${sim} ${dir})
trace_plot_test(cli.trace_plot.column EXIT 0
                MATCH "<svg [^>]*width=\"336\""
                NO_MATCH "font-size=\"[0-8](\\.[0-9]*)?\""
                COMMAND sh -c "\"$0\" trace plot \"$1/a.rld\" --width column -o \"$1/column.svg\" && cat \"$1/column.svg\""
                        ${sim} ${dir})
trace_plot_test(cli.trace_plot.bad_width EXIT 2 MATCH "--width: 'wide' is not a whole number from 300 to 8192, nor column"
                COMMAND ${sim} trace plot ${dir}/a.rld --width wide -o ${dir}/wide.svg)
trace_plot_test(cli.trace_plot.bad_format EXIT 2 MATCH "--format: svg or pdf, not png"
                COMMAND ${sim} trace plot ${dir}/a.rld --format png -o ${dir}/a.png)
# A PDF: its header, and with poppler's pdfinfo (when installed; else the test is skipped) one page of
# 3.5 in (252 pt) for the column preset. --format pdf writes PDF whatever the name.
trace_plot_test(cli.trace_plot.pdf EXIT 0 MATCH "^%PDF-1\\.[0-9].*Pages: +1.*Page size: +252 x [0-9.]+ pts"
                COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/pdf_figure.sh ${sim} ${dir}/a.rld ${dir}/a.pdf)
set_tests_properties(cli.trace_plot.pdf PROPERTIES SKIP_REGULAR_EXPRESSION "pdfinfo not installed: SKIPPED")
trace_plot_test(cli.trace_plot.format_pdf EXIT 0 MATCH "^%PDF-"
                COMMAND sh -c "\"$0\" trace plot \"$1/a.rld\" --format pdf -o \"$1/a_pdf.svg\" && head -c 8 \"$1/a_pdf.svg\""
                        ${sim} ${dir})
# trace compare -o: titled by what was compared (two a.rld in different folders are told apart), the
# offset and gain under it, the key with the table's durations; PDF too.
trace_plot_test(cli.trace_plot.compare_overlay EXIT 0
                MATCH ">copy/a\\.rld \\(measured\\) vs trace_plot/a\\.rld \\(simulated\\)</text>.*>offset 0\\.000 ms, gain 1\\.000</text>.*data-number=\"0\">0 conv1 sim [0-9.]+ ms, meas [0-9.]+ ms \\(\\+0\\.0 %\\)</text>"
                COMMAND sh -c "mkdir -p \"$1/copy\" && cp \"$1/a.rld\" \"$1/copy/a.rld\" && \"$0\" trace compare \"$1/copy/a.rld\" \"$1/a.rld\" -o \"$1/cmp.svg\" > /dev/null && cat \"$1/cmp.svg\""
                        ${sim} ${dir})
trace_plot_test(cli.trace_plot.compare_pdf EXIT 0 MATCH "^%PDF-"
                COMMAND sh -c "\"$0\" trace compare \"$1/a.rld\" \"$1/a.rld\" -o \"$1/cmp.pdf\" --title \"\" > /dev/null && head -c 8 \"$1/cmp.pdf\""
                        ${sim} ${dir})
