<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en_US">
<context>
    <name>finlab::ui::ChartView</name>
    <message>
        <location filename="../ui/plot/chart_view.cpp" line="38"/>
        <source>%1: the file name must end in .png, .svg or .pdf</source>
        <translation>%1: the file name must end in .png, .svg or .pdf</translation>
    </message>
    <message>
        <location filename="../ui/plot/chart_view.cpp" line="42"/>
        <source>%1: the size %2 x %3 is outside 16..20000 pixels</source>
        <translation>%1: the size %2 x %3 is outside 16..20000 pixels</translation>
    </message>
    <message>
        <location filename="../ui/plot/chart_view.cpp" line="86"/>
        <source>%1: cannot write the image</source>
        <translation>%1: cannot write the image</translation>
    </message>
</context>
<context>
    <name>finlab::ui::ExperimentsMenu</name>
    <message>
        <location filename="../ui/wizards/experiments_menu.cpp" line="36"/>
        <source>E&amp;xperiments</source>
        <translation>E&amp;xperiments</translation>
    </message>
    <message>
        <location filename="../ui/wizards/experiments_menu.cpp" line="37"/>
        <source>&amp;Sweep…</source>
        <translation>&amp;Sweep…</translation>
    </message>
    <message>
        <location filename="../ui/wizards/experiments_menu.cpp" line="38"/>
        <source>&amp;Resume a session…</source>
        <translation>&amp;Resume a session…</translation>
    </message>
    <message>
        <location filename="../ui/wizards/experiments_menu.cpp" line="39"/>
        <source>&amp;Modulated sweep…</source>
        <translation>&amp;Modulated sweep…</translation>
    </message>
    <message>
        <location filename="../ui/wizards/experiments_menu.cpp" line="40"/>
        <source>S&amp;tep test…</source>
        <translation>S&amp;tep test…</translation>
    </message>
    <message>
        <location filename="../ui/wizards/experiments_menu.cpp" line="60"/>
        <source>Resume a sweep session</source>
        <translation>Resume a sweep session</translation>
    </message>
    <message>
        <location filename="../ui/wizards/experiments_menu.cpp" line="69"/>
        <source>Resume a session</source>
        <translation>Resume a session</translation>
    </message>
</context>
<context>
    <name>finlab::ui::ExportDialog</name>
    <message>
        <location filename="../ui/export_dialog.cpp" line="16"/>
        <source>Export plot image</source>
        <translation>Export plot image</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="16"/>
        <source>Export plot data</source>
        <translation>Export plot data</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="18"/>
        <source>File to write: .png, .svg or .pdf</source>
        <translation>File to write: .png, .svg or .pdf</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="18"/>
        <source>CSV file to write</source>
        <translation>CSV file to write</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="19"/>
        <source>Browse…</source>
        <translation>Browse…</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="20"/>
        <source>Choose the file</source>
        <translation>Choose the file</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="22"/>
        <source>Images (*.png *.svg *.pdf)</source>
        <translation>Images (*.png *.svg *.pdf)</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="22"/>
        <source>CSV files (*.csv)</source>
        <translation>CSV files (*.csv)</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="31"/>
        <source>File:</source>
        <translation>File:</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="37"/>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="41"/>
        <source>Width of the image (points for PDF)</source>
        <translation>Width of the image (points for PDF)</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="42"/>
        <source>Height of the image (points for PDF)</source>
        <translation>Height of the image (points for PDF)</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="43"/>
        <source>Width:</source>
        <translation>Width:</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="44"/>
        <source>Height:</source>
        <translation>Height:</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="46"/>
        <source>Visible range</source>
        <translation>Visible range</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="47"/>
        <source>Whole history</source>
        <translation>Whole history</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="49"/>
        <source>Only the rows inside the plot&apos;s time axis</source>
        <translation>Only the rows inside the plot&apos;s time axis</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="50"/>
        <source>Every row the plot holds</source>
        <translation>Every row the plot holds</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="51"/>
        <source>Rows:</source>
        <translation>Rows:</translation>
    </message>
</context>
<context>
    <name>finlab::ui::FinComparisonView</name>
    <message>
        <location filename="../ui/sessions/fin_comparison_view.cpp" line="60"/>
        <source>no such row</source>
        <translation>no such row</translation>
    </message>
    <message>
        <location filename="../ui/sessions/fin_comparison_view.cpp" line="77"/>
        <location filename="../ui/sessions/fin_comparison_view.cpp" line="120"/>
        <source>Note saved in %1</source>
        <translation>Note saved in %1</translation>
    </message>
    <message>
        <location filename="../ui/sessions/fin_comparison_view.cpp" line="79"/>
        <location filename="../ui/sessions/fin_comparison_view.cpp" line="122"/>
        <source>Fin note</source>
        <translation>Fin note</translation>
    </message>
    <message>
        <location filename="../ui/sessions/fin_comparison_view.cpp" line="92"/>
        <source>%1 (interrupted)</source>
        <translation>%1 (interrupted)</translation>
    </message>
    <message>
        <location filename="../ui/sessions/fin_comparison_view.cpp" line="112"/>
        <source>not tried</source>
        <translation>not tried</translation>
    </message>
    <message>
        <location filename="../ui/sessions/fin_comparison_view.cpp" line="112"/>
        <source>yes</source>
        <translation>yes</translation>
    </message>
    <message>
        <location filename="../ui/sessions/fin_comparison_view.cpp" line="112"/>
        <source>no</source>
        <translation>no</translation>
    </message>
    <message>
        <location filename="../ui/sessions/fin_comparison_view.cpp" line="113"/>
        <source>Does the robot swim with this fin? Saved in the session&apos;s folder</source>
        <translation>Does the robot swim with this fin? Saved in the session&apos;s folder</translation>
    </message>
    <message>
        <location filename="../ui/sessions/fin_comparison_view.cpp" line="134"/>
        <source>Mean forward force at each fin&apos;s best regime</source>
        <translation>Mean forward force at each fin&apos;s best regime</translation>
    </message>
    <message>
        <location filename="../ui/sessions/fin_comparison_view.cpp" line="135"/>
        <source>fin (thickness in mm, size)</source>
        <translation>fin (thickness in mm, size)</translation>
    </message>
    <message>
        <location filename="../ui/sessions/fin_comparison_view.cpp" line="136"/>
        <source>force (N)</source>
        <translation>force (N)</translation>
    </message>
    <message>
        <location filename="../ui/sessions/fin_comparison_view.cpp" line="137"/>
        <source>measured</source>
        <translation>measured</translation>
    </message>
    <message>
        <location filename="../ui/sessions/fin_comparison_view.cpp" line="138"/>
        <source>paper</source>
        <translation>paper</translation>
    </message>
    <message>
        <location filename="../ui/sessions/fin_comparison_view.cpp" line="165"/>
        <source>Select sweep sessions recorded with different fins in the Sessions tab and press Compare fins. Each row is the best regime the sweep found; the paper&apos;s value is shown for the simulated rig. Swims and Note are yours: they are saved in the session&apos;s folder (fin_note.json).</source>
        <translation>Select sweep sessions recorded with different fins in the Sessions tab and press Compare fins. Each row is the best regime the sweep found; the paper&apos;s value is shown for the simulated rig. Swims and Note are yours: they are saved in the session&apos;s folder (fin_note.json).</translation>
    </message>
    <message>
        <location filename="../ui/sessions/fin_comparison_view.cpp" line="168"/>
        <source>Mean forward force at each fin&apos;s best regime; on the simulated rig the paper&apos;s value beside it</source>
        <translation>Mean forward force at each fin&apos;s best regime; on the simulated rig the paper&apos;s value beside it</translation>
    </message>
    <message>
        <location filename="../ui/sessions/fin_comparison_view.cpp" line="169"/>
        <source>Fin</source>
        <translation>Fin</translation>
    </message>
    <message>
        <location filename="../ui/sessions/fin_comparison_view.cpp" line="169"/>
        <source>Rig</source>
        <translation>Rig</translation>
    </message>
    <message>
        <location filename="../ui/sessions/fin_comparison_view.cpp" line="169"/>
        <source>Tests</source>
        <translation>Tests</translation>
    </message>
    <message>
        <location filename="../ui/sessions/fin_comparison_view.cpp" line="169"/>
        <source>a (deg)</source>
        <translation>a (deg)</translation>
    </message>
    <message>
        <location filename="../ui/sessions/fin_comparison_view.cpp" line="169"/>
        <source>b (deg)</source>
        <translation>b (deg)</translation>
    </message>
    <message>
        <location filename="../ui/sessions/fin_comparison_view.cpp" line="169"/>
        <source>f (Hz)</source>
        <translation>f (Hz)</translation>
    </message>
    <message>
        <location filename="../ui/sessions/fin_comparison_view.cpp" line="170"/>
        <source>Forward (N)</source>
        <translation>Forward (N)</translation>
    </message>
    <message>
        <location filename="../ui/sessions/fin_comparison_view.cpp" line="170"/>
        <source>Paper (N)</source>
        <translation>Paper (N)</translation>
    </message>
    <message>
        <location filename="../ui/sessions/fin_comparison_view.cpp" line="170"/>
        <source>Swims</source>
        <translation>Swims</translation>
    </message>
    <message>
        <location filename="../ui/sessions/fin_comparison_view.cpp" line="170"/>
        <source>Note</source>
        <translation>Note</translation>
    </message>
</context>
<context>
    <name>finlab::ui::HeatmapView</name>
    <message>
        <location filename="../ui/wizards/heatmap_view.cpp" line="190"/>
        <source>%1: the file name must end in .png or .svg</source>
        <translation>%1: the file name must end in .png or .svg</translation>
    </message>
    <message>
        <location filename="../ui/wizards/heatmap_view.cpp" line="217"/>
        <source>%1: cannot write the image</source>
        <translation>%1: cannot write the image</translation>
    </message>
</context>
<context>
    <name>finlab::ui::MainWindow</name>
    <message>
        <location filename="../ui/main_window.cpp" line="82"/>
        <source>Rig error, tail centred: %1</source>
        <translation>Rig error, tail centred: %1</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="214"/>
        <source>Stopped: tail centred</source>
        <translation>Stopped: tail centred</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="242"/>
        <location filename="../ui/main_window.cpp" line="255"/>
        <source>Saved %1</source>
        <translation>Saved %1</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="244"/>
        <location filename="../ui/main_window.cpp" line="257"/>
        <source>Export</source>
        <translation>Export</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="293"/>
        <location filename="../ui/main_window.cpp" line="376"/>
        <source>About FinLab</source>
        <translation>About FinLab</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="294"/>
        <source>&lt;h3&gt;FinLab&lt;/h3&gt;&lt;p&gt;Identifying and controlling the thrust of a fish-inspired robot&apos;s flapping tail on a force-sensor rig.&lt;/p&gt;&lt;p&gt;%1&lt;/p&gt;</source>
        <translation>&lt;h3&gt;FinLab&lt;/h3&gt;&lt;p&gt;Identifying and controlling the thrust of a fish-inspired robot&apos;s flapping tail on a force-sensor rig.&lt;/p&gt;&lt;p&gt;%1&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="352"/>
        <source>FinLab — %1</source>
        <translation>FinLab — %1</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="352"/>
        <source>FinLab</source>
        <translation>FinLab</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="353"/>
        <source>Rig</source>
        <translation>Rig</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="353"/>
        <source>Tail</source>
        <translation>Tail</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="353"/>
        <source>Recording</source>
        <translation>Recording</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="353"/>
        <source>Force vector</source>
        <translation>Force vector</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="353"/>
        <source>Statistics</source>
        <translation>Statistics</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="356"/>
        <source>&amp;File</source>
        <translation>&amp;File</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="356"/>
        <source>&amp;Rig</source>
        <translation>&amp;Rig</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="356"/>
        <source>&amp;Tail</source>
        <translation>&amp;Tail</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="356"/>
        <source>&amp;View</source>
        <translation>&amp;View</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="356"/>
        <source>&amp;Help</source>
        <translation>&amp;Help</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="356"/>
        <source>&amp;Language</source>
        <translation>&amp;Language</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="364"/>
        <source>STOP</source>
        <translation>STOP</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="364"/>
        <source>Stop flapping and centre the tail (Esc)</source>
        <translation>Stop flapping and centre the tail (Esc)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="365"/>
        <source>Disconnect</source>
        <translation>Disconnect</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="365"/>
        <source>Connect</source>
        <translation>Connect</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="366"/>
        <source>Connect to the rig chosen in the Rig panel, or disconnect (Ctrl+K)</source>
        <translation>Connect to the rig chosen in the Rig panel, or disconnect (Ctrl+K)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="367"/>
        <source>Tare</source>
        <translation>Tare</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="367"/>
        <source>Zero the sensor with the tail held still (Ctrl+T)</source>
        <translation>Zero the sensor with the tail held still (Ctrl+T)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="368"/>
        <source>Start flapping</source>
        <translation>Start flapping</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="368"/>
        <source>Send a, b, f from the Tail panel (F5)</source>
        <translation>Send a, b, f from the Tail panel (F5)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="369"/>
        <source>Record</source>
        <translation>Record</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="369"/>
        <source>Start or stop recording into a session folder (Ctrl+R)</source>
        <translation>Start or stop recording into a session folder (Ctrl+R)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="370"/>
        <source>Open recording…</source>
        <translation>Open recording…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="370"/>
        <source>Open a recorded CSV and replay it (Ctrl+O)</source>
        <translation>Open a recorded CSV and replay it (Ctrl+O)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="371"/>
        <source>Export plot image…</source>
        <translation>Export plot image…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="371"/>
        <source>Save the active plot as PNG, SVG or PDF (Ctrl+E)</source>
        <translation>Save the active plot as PNG, SVG or PDF (Ctrl+E)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="372"/>
        <source>Export plot data…</source>
        <translation>Export plot data…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="372"/>
        <source>Save the data of the active plot as CSV (Ctrl+Shift+E)</source>
        <translation>Save the data of the active plot as CSV (Ctrl+Shift+E)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="373"/>
        <source>Pause plots</source>
        <translation>Pause plots</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="373"/>
        <source>Freeze or resume the plots (Space)</source>
        <translation>Freeze or resume the plots (Space)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="374"/>
        <source>Follow latest</source>
        <translation>Follow latest</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="374"/>
        <source>Undo zoom and pan (Home)</source>
        <translation>Undo zoom and pan (Home)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="375"/>
        <source>Quit</source>
        <translation>Quit</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="375"/>
        <source>Centre the tail, close the rig and quit (Ctrl+Q)</source>
        <translation>Centre the tail, close the rig and quit (Ctrl+Q)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="376"/>
        <source>Versions of FinLab and its libraries (F1)</source>
        <translation>Versions of FinLab and its libraries (F1)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="377"/>
        <source>Sessions…</source>
        <translation>Sessions…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="377"/>
        <source>Past sessions: open, report, compare fins (Ctrl+Shift+O)</source>
        <translation>Past sessions: open, report, compare fins (Ctrl+Shift+O)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="378"/>
        <source>System language</source>
        <translation>System language</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="378"/>
        <source>Follow the system&apos;s language</source>
        <translation>Follow the system&apos;s language</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="381"/>
        <source>Stop</source>
        <translation>Stop</translation>
    </message>
</context>
<context>
    <name>finlab::ui::PlotView</name>
    <message>
        <location filename="../ui/plot/plot_view.cpp" line="255"/>
        <source>%1: the plot has no data</source>
        <translation>%1: the plot has no data</translation>
    </message>
</context>
<context>
    <name>finlab::ui::PlotsPanel</name>
    <message>
        <location filename="../ui/plots_panel.cpp" line="152"/>
        <source>Time window:</source>
        <translation>Time window:</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="153"/>
        <source>5 s</source>
        <translation>5 s</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="153"/>
        <source>10 s</source>
        <translation>10 s</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="153"/>
        <source>30 s</source>
        <translation>30 s</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="153"/>
        <source>1 min</source>
        <translation>1 min</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="153"/>
        <source>5 min</source>
        <translation>5 min</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="153"/>
        <source>30 min</source>
        <translation>30 min</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="153"/>
        <source>Whole history</source>
        <translation>Whole history</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="156"/>
        <source>How much of the latest data the plots show</source>
        <translation>How much of the latest data the plots show</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="157"/>
        <source>Pause</source>
        <translation>Pause</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="158"/>
        <source>Freeze the plots to read them; acquisition and recording go on (Space)</source>
        <translation>Freeze the plots to read them; acquisition and recording go on (Space)</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="159"/>
        <source>Follow</source>
        <translation>Follow</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="160"/>
        <source>Undo zoom and pan and follow the latest data again (Home)</source>
        <translation>Undo zoom and pan and follow the latest data again (Home)</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="161"/>
        <source>Export image…</source>
        <translation>Export image…</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="162"/>
        <source>Save the active plot as PNG, SVG or PDF at a chosen size</source>
        <translation>Save the active plot as PNG, SVG or PDF at a chosen size</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="163"/>
        <source>Export data…</source>
        <translation>Export data…</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="164"/>
        <source>Save the data behind the active plot (visible range or all) as CSV</source>
        <translation>Save the data behind the active plot (visible range or all) as CSV</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="165"/>
        <source>wheel: zoom · drag: pan · click / shift+click: cursors</source>
        <translation>wheel: zoom · drag: pan · click / shift+click: cursors</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="166"/>
        <source>t [s]</source>
        <translation>t [s]</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="167"/>
        <source>Raw forces</source>
        <translation>Raw forces</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="168"/>
        <location filename="../ui/plots_panel.cpp" line="172"/>
        <source>force [N]</source>
        <translation>force [N]</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="169"/>
        <source>Raw torques</source>
        <translation>Raw torques</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="170"/>
        <source>torque [N·m]</source>
        <translation>torque [N·m]</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="171"/>
        <source>Forward and lateral force</source>
        <translation>Forward and lateral force</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="173"/>
        <source>Commanded tail angle</source>
        <translation>Commanded tail angle</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="174"/>
        <source>θ [deg]</source>
        <translation>θ [deg]</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="175"/>
        <source>forward</source>
        <translation>forward</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="175"/>
        <source>lateral</source>
        <translation>lateral</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="175"/>
        <source>forward (cycle)</source>
        <translation>forward (cycle)</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="175"/>
        <source>lateral (cycle)</source>
        <translation>lateral (cycle)</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="176"/>
        <source>θ commanded</source>
        <translation>θ commanded</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="177"/>
        <source>Cycle-mean force [N], 0° = forward</source>
        <translation>Cycle-mean force [N], 0° = forward</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="178"/>
        <source>latest cycle</source>
        <translation>latest cycle</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="178"/>
        <source>cycle means in the window</source>
        <translation>cycle means in the window</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="180"/>
        <source>Click to make this the active plot (statistics, export)</source>
        <translation>Click to make this the active plot (statistics, export)</translation>
    </message>
</context>
<context>
    <name>finlab::ui::PolarView</name>
    <message>
        <location filename="../ui/plot/polar_view.cpp" line="119"/>
        <source>%1: the plot has no data</source>
        <translation>%1: the plot has no data</translation>
    </message>
</context>
<context>
    <name>finlab::ui::ProfileParamsPage</name>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="37"/>
        <source>Parameters</source>
        <translation>Parameters</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="40"/>
        <source> deg</source>
        <translation> deg</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="40"/>
        <source> Hz</source>
        <translation> Hz</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="40"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="42"/>
        <source>At a fixed frequency the amplitude (and the offset) follow slow sines: the data for the least-squares model of the forces.</source>
        <translation>At a fixed frequency the amplitude (and the offset) follow slow sines: the data for the least-squares model of the forces.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="45"/>
        <source>Amplitude: b = 0, a = base + |swing · sin(2π a_mod t)|</source>
        <translation>Amplitude: b = 0, a = base + |swing · sin(2π a_mod t)|</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="46"/>
        <source>Amplitude and offset: b = b_amp · sin(2π b_mod t), a = base + |(swing − |b|) · sin(2π a_mod t)|</source>
        <translation>Amplitude and offset: b = b_amp · sin(2π b_mod t), a = base + |(swing − |b|) · sin(2π a_mod t)|</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="55"/>
        <source>Profile:</source>
        <translation>Profile:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="56"/>
        <location filename="../ui/wizards/profile_params_page.cpp" line="82"/>
        <source>Frequency f (--f):</source>
        <translation>Frequency f (--f):</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="56"/>
        <source>Smallest amplitude (--a-base):</source>
        <translation>Smallest amplitude (--a-base):</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="57"/>
        <source>Amplitude swing (--a-swing):</source>
        <translation>Amplitude swing (--a-swing):</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="57"/>
        <source>Amplitude modulation (--a-mod):</source>
        <translation>Amplitude modulation (--a-mod):</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="58"/>
        <source>Offset amplitude (--b-amp):</source>
        <translation>Offset amplitude (--b-amp):</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="58"/>
        <source>Offset modulation (--b-mod):</source>
        <translation>Offset modulation (--b-mod):</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="59"/>
        <source>Duration (--duration):</source>
        <translation>Duration (--duration):</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="65"/>
        <source>Step the amplitude or the offset at an operating point; each repeat holds the first value, then the second: the data for the FOPDT fits of the force magnitude and angle.</source>
        <translation>Step the amplitude or the offset at an operating point; each repeat holds the first value, then the second: the data for the FOPDT fits of the force magnitude and angle.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="68"/>
        <source>Amplitude steps (a)</source>
        <translation>Amplitude steps (a)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="69"/>
        <source>Offset steps (b)</source>
        <translation>Offset steps (b)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="79"/>
        <source>Kind (--kind):</source>
        <translation>Kind (--kind):</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="80"/>
        <source>Before the step (--from):</source>
        <translation>Before the step (--from):</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="80"/>
        <source>After the step (--to):</source>
        <translation>After the step (--to):</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="81"/>
        <source>Amplitude a (--a):</source>
        <translation>Amplitude a (--a):</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="81"/>
        <source>Offset b (--b):</source>
        <translation>Offset b (--b):</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="82"/>
        <source>Seconds before (--pre):</source>
        <translation>Seconds before (--pre):</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="83"/>
        <source>Seconds after (--post):</source>
        <translation>Seconds after (--post):</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="86"/>
        <source>Repeats (--repeats):</source>
        <translation>Repeats (--repeats):</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="101"/>
        <source>Tare first (--tare):</source>
        <translation>Tare first (--tare):</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="103"/>
        <source>Browse…</source>
        <translation>Browse…</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="108"/>
        <source>Folder (--out):</source>
        <translation>Folder (--out):</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="116"/>
        <source>Run</source>
        <translation>Run</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="140"/>
        <source>Output folder</source>
        <translation>Output folder</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="154"/>
        <source>No rig is connected: connect one in the Rig panel first.</source>
        <translation>No rig is connected: connect one in the Rig panel first.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="156"/>
        <source>Another experiment is running: wait for it to end or abort it first.</source>
        <translation>Another experiment is running: wait for it to end or abort it first.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="187"/>
        <source>Refused: %1</source>
        <translation>Refused: %1</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="190"/>
        <source>Folder: give the output folder.</source>
        <translation>Folder: give the output folder.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="192"/>
        <source>Folder: %1 already holds a recording; choose another folder.</source>
        <translation>Folder: %1 already holds a recording; choose another folder.</translation>
    </message>
</context>
<context>
    <name>finlab::ui::ProfileResultPage</name>
    <message>
        <location filename="../ui/wizards/profile_result_page.cpp" line="18"/>
        <source>Result</source>
        <translation>Result</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_result_page.cpp" line="54"/>
        <source>Cannot read the samples: %1</source>
        <translation>Cannot read the samples: %1</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_result_page.cpp" line="66"/>
        <source>Force magnitude |(forward, lateral)| of the cycle means</source>
        <translation>Force magnitude |(forward, lateral)| of the cycle means</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_result_page.cpp" line="67"/>
        <source>magnitude (N)</source>
        <translation>magnitude (N)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_result_page.cpp" line="68"/>
        <location filename="../ui/wizards/profile_result_page.cpp" line="74"/>
        <source>t from the start (s)</source>
        <translation>t from the start (s)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_result_page.cpp" line="68"/>
        <source>N</source>
        <translation>N</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_result_page.cpp" line="69"/>
        <source>Force angle atan2(lateral, forward) and the commanded tail</source>
        <translation>Force angle atan2(lateral, forward) and the commanded tail</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_result_page.cpp" line="71"/>
        <source>angle (deg)</source>
        <translation>angle (deg)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_result_page.cpp" line="72"/>
        <source>a (deg)</source>
        <translation>a (deg)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_result_page.cpp" line="73"/>
        <source>b (deg)</source>
        <translation>b (deg)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_result_page.cpp" line="74"/>
        <source>deg</source>
        <translation>deg</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_result_page.cpp" line="81"/>
        <source>%1 samples in %2.</source>
        <translation>%1 samples in %2.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_result_page.cpp" line="83"/>
        <source>Fit the first-order-plus-dead-time model with: finlab fit-step --in %1 --input %2 --output magnitude_cycle_N --json model.json</source>
        <translation>Fit the first-order-plus-dead-time model with: finlab fit-step --in %1 --input %2 --output magnitude_cycle_N --json model.json</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_result_page.cpp" line="89"/>
        <source>step</source>
        <translation>step</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_result_page.cpp" line="89"/>
        <source>at t (s)</source>
        <translation>at t (s)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_result_page.cpp" line="89"/>
        <source>magnitude before (N)</source>
        <translation>magnitude before (N)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_result_page.cpp" line="89"/>
        <source>magnitude after (N)</source>
        <translation>magnitude after (N)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_result_page.cpp" line="90"/>
        <source>angle before (deg)</source>
        <translation>angle before (deg)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_result_page.cpp" line="90"/>
        <source>angle after (deg)</source>
        <translation>angle after (deg)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_result_page.cpp" line="103"/>
        <source>Cycle-averaged forward force against a: r = %1.</source>
        <translation>Cycle-averaged forward force against a: r = %1.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_result_page.cpp" line="105"/>
        <source>Lateral force against b: r = %1.</source>
        <translation>Lateral force against b: r = %1.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_result_page.cpp" line="106"/>
        <source>Fit the static models with: finlab fit --in %1/samples.csv</source>
        <translation>Fit the static models with: finlab fit --in %1/samples.csv</translation>
    </message>
</context>
<context>
    <name>finlab::ui::ProfileRunPage</name>
    <message>
        <location filename="../ui/wizards/profile_run_page.cpp" line="20"/>
        <source>Run</source>
        <translation>Run</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_run_page.cpp" line="24"/>
        <source>%p %</source>
        <translation>%p %</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_run_page.cpp" line="25"/>
        <source>Abort</source>
        <translation>Abort</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_run_page.cpp" line="28"/>
        <source>Cycle-averaged force</source>
        <translation>Cycle-averaged force</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_run_page.cpp" line="30"/>
        <source>forward (N)</source>
        <translation>forward (N)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_run_page.cpp" line="31"/>
        <source>lateral (N)</source>
        <translation>lateral (N)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_run_page.cpp" line="32"/>
        <source>t (s)</source>
        <translation>t (s)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_run_page.cpp" line="32"/>
        <source>N</source>
        <translation>N</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_run_page.cpp" line="83"/>
        <source>Cannot start: %1</source>
        <translation>Cannot start: %1</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_run_page.cpp" line="95"/>
        <source>Taring, then %1 s of %2 into %3.</source>
        <translation>Taring, then %1 s of %2 into %3.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_run_page.cpp" line="97"/>
        <source>step test</source>
        <translation>step test</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_run_page.cpp" line="97"/>
        <source>modulated sweep</source>
        <translation>modulated sweep</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_run_page.cpp" line="132"/>
        <source>The run failed: %1. The tail is centred.</source>
        <translation>The run failed: %1. The tail is centred.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_run_page.cpp" line="134"/>
        <source>Aborted; the tail is centred and the %1 samples so far are in %2.</source>
        <translation>Aborted; the tail is centred and the %1 samples so far are in %2.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_run_page.cpp" line="142"/>
        <source>Recorded %1 samples to %2.</source>
        <translation>Recorded %1 samples to %2.</translation>
    </message>
</context>
<context>
    <name>finlab::ui::ProfileWizard</name>
    <message>
        <location filename="../ui/wizards/profile_wizard.cpp" line="12"/>
        <source>Step test</source>
        <translation>Step test</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_wizard.cpp" line="12"/>
        <source>Modulated sweep</source>
        <translation>Modulated sweep</translation>
    </message>
</context>
<context>
    <name>finlab::ui::RecordingPanel</name>
    <message>
        <location filename="../ui/recording_panel.cpp" line="57"/>
        <source>Folder for recording sessions</source>
        <translation>Folder for recording sessions</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="68"/>
        <source>Open a recording</source>
        <translation>Open a recording</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="69"/>
        <source>CSV files (*.csv);;All files (*)</source>
        <translation>CSV files (*.csv);;All files (*)</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="87"/>
        <source>Cannot record: %1</source>
        <translation>Cannot record: %1</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="90"/>
        <source>Recording into %1</source>
        <translation>Recording into %1</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="100"/>
        <source>Recording stopped with an error: %1</source>
        <translation>Recording stopped with an error: %1</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="103"/>
        <source>Recorded %1 samples to %2</source>
        <translation>Recorded %1 samples to %2</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="111"/>
        <source>Cannot open: %1</source>
        <translation>Cannot open: %1</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="114"/>
        <source>Replaying %1 (%2 samples)</source>
        <translation>Replaying %1 (%2 samples)</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="122"/>
        <source>Stop recording</source>
        <translation>Stop recording</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="122"/>
        <source>Record</source>
        <translation>Record</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="128"/>
        <source>Recording: %1 samples in %2</source>
        <translation>Recording: %1 samples in %2</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="130"/>
        <source>Replay of %1</source>
        <translation>Replay of %1</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="132"/>
        <source>Not recording</source>
        <translation>Not recording</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="144"/>
        <source>Sessions folder:</source>
        <translation>Sessions folder:</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="145"/>
        <source>Each recording gets its own folder in here, named after its start time</source>
        <translation>Each recording gets its own folder in here, named after its start time</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="146"/>
        <source>Browse…</source>
        <translation>Browse…</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="147"/>
        <source>Choose the folder for recording sessions</source>
        <translation>Choose the folder for recording sessions</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="148"/>
        <source>Notes:</source>
        <translation>Notes:</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="149"/>
        <source>Free text saved as notes.txt next to the samples (editable while recording)</source>
        <translation>Free text saved as notes.txt next to the samples (editable while recording)</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="150"/>
        <source>Open recording…</source>
        <translation>Open recording…</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="151"/>
        <source>Open a recorded samples CSV and replay it through the plots (Ctrl+O)</source>
        <translation>Open a recorded samples CSV and replay it through the plots (Ctrl+O)</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="152"/>
        <source>Start or stop recording every sample into a new session folder (Ctrl+R)</source>
        <translation>Start or stop recording every sample into a new session folder (Ctrl+R)</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="153"/>
        <source>What is being recorded or replayed</source>
        <translation>What is being recorded or replayed</translation>
    </message>
</context>
<context>
    <name>finlab::ui::RigPanel</name>
    <message>
        <location filename="../ui/rig_panel.cpp" line="115"/>
        <source>Taring: the tail is held still for 2 s</source>
        <translation>Taring: the tail is held still for 2 s</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="119"/>
        <source>Tare done</source>
        <translation>Tare done</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="119"/>
        <source>Tare failed: %1</source>
        <translation>Tare failed: %1</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="169"/>
        <source>Choose the FT300&apos;s serial port first</source>
        <translation>Choose the FT300&apos;s serial port first</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="174"/>
        <source>Cannot connect: %1</source>
        <translation>Cannot connect: %1</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="177"/>
        <source>Connected: %1</source>
        <translation>Connected: %1</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="192"/>
        <location filename="../ui/rig_panel.cpp" line="263"/>
        <source>(none)</source>
        <translation>(none)</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="201"/>
        <source>Not connected</source>
        <translation>Not connected</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="205"/>
        <source>Stream: %1 frames, %2 frames/s, %3 CRC errors, %4 resyncs, %5 gaps</source>
        <translation>Stream: %1 frames, %2 frames/s, %3 CRC errors, %4 resyncs, %5 gaps</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="227"/>
        <source>Disconnect</source>
        <translation>Disconnect</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="227"/>
        <source>Connect</source>
        <translation>Connect</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="233"/>
        <source>Sensor and rig:</source>
        <translation>Sensor and rig:</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="246"/>
        <source>Rig:</source>
        <translation>Rig:</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="247"/>
        <source>Simulated tank</source>
        <translation>Simulated tank</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="248"/>
        <source>Hardware (FT300, servo, UR5)</source>
        <translation>Hardware (FT300, servo, UR5)</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="249"/>
        <source>The simulated tank rig, or the hardware on serial ports and the network</source>
        <translation>The simulated tank rig, or the hardware on serial ports and the network</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="250"/>
        <source>Simulator</source>
        <translation>Simulator</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="251"/>
        <source>Fin:</source>
        <translation>Fin:</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="252"/>
        <source>The fin design the simulated tank reproduces (the paper&apos;s fin table)</source>
        <translation>The fin design the simulated tank reproduces (the paper&apos;s fin table)</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="253"/>
        <source>Seed:</source>
        <translation>Seed:</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="254"/>
        <source>Seed of the simulated sensor noise: the same seed gives the same run</source>
        <translation>Seed of the simulated sensor noise: the same seed gives the same run</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="255"/>
        <source>Speed:</source>
        <translation>Speed:</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="256"/>
        <source>How much faster than real time the simulated rig runs</source>
        <translation>How much faster than real time the simulated rig runs</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="257"/>
        <source>Hardware</source>
        <translation>Hardware</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="258"/>
        <source>FT300 port:</source>
        <translation>FT300 port:</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="259"/>
        <source>Serial port of the Robotiq FT300 force-torque sensor</source>
        <translation>Serial port of the Robotiq FT300 force-torque sensor</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="260"/>
        <source>Servo port:</source>
        <translation>Servo port:</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="261"/>
        <source>Serial port of the Arduino driving the tail servo (none: sensor only)</source>
        <translation>Serial port of the Arduino driving the tail servo (none: sensor only)</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="264"/>
        <source>UR5 host:</source>
        <translation>UR5 host:</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="265"/>
        <source>none</source>
        <translation>none</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="266"/>
        <source>Host name or address of the UR5 arm that tows the rig (empty: no tow)</source>
        <translation>Host name or address of the UR5 arm that tows the rig (empty: no tow)</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="267"/>
        <source>Open the rig and start acquiring, or centre the tail and close it</source>
        <translation>Open the rig and start acquiring, or centre the tail and close it</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="268"/>
        <source>Tare</source>
        <translation>Tare</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="269"/>
        <source>Hold the tail still for 2 s and take the mean as the sensor&apos;s zero</source>
        <translation>Hold the tail still for 2 s and take the mean as the sensor&apos;s zero</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="270"/>
        <source>What the rig reports about itself; written into every recording</source>
        <translation>What the rig reports about itself; written into every recording</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="271"/>
        <source>Frames received, rate, and frames lost to CRC errors, resyncs or gaps</source>
        <translation>Frames received, rate, and frames lost to CRC errors, resyncs or gaps</translation>
    </message>
</context>
<context>
    <name>finlab::ui::SessionStatusBar</name>
    <message>
        <location filename="../ui/session_status_bar.cpp" line="31"/>
        <source>Simulated rig</source>
        <translation>Simulated rig</translation>
    </message>
    <message>
        <location filename="../ui/session_status_bar.cpp" line="31"/>
        <source>Hardware rig: %1</source>
        <translation>Hardware rig: %1</translation>
    </message>
    <message>
        <location filename="../ui/session_status_bar.cpp" line="32"/>
        <source>No rig</source>
        <translation>No rig</translation>
    </message>
    <message>
        <location filename="../ui/session_status_bar.cpp" line="32"/>
        <source>Replay</source>
        <translation>Replay</translation>
    </message>
    <message>
        <location filename="../ui/session_status_bar.cpp" line="33"/>
        <source>connected</source>
        <translation>connected</translation>
    </message>
    <message>
        <location filename="../ui/session_status_bar.cpp" line="33"/>
        <source>disconnected</source>
        <translation>disconnected</translation>
    </message>
    <message>
        <location filename="../ui/session_status_bar.cpp" line="35"/>
        <source>%1 samples/s</source>
        <translation>%1 samples/s</translation>
    </message>
    <message>
        <location filename="../ui/session_status_bar.cpp" line="36"/>
        <source>dropped %1 · CRC errors %2</source>
        <translation>dropped %1 · CRC errors %2</translation>
    </message>
    <message>
        <location filename="../ui/session_status_bar.cpp" line="37"/>
        <source>● recording (%1 samples)</source>
        <translation>● recording (%1 samples)</translation>
    </message>
    <message>
        <location filename="../ui/session_status_bar.cpp" line="37"/>
        <source>not recording</source>
        <translation>not recording</translation>
    </message>
    <message>
        <location filename="../ui/session_status_bar.cpp" line="40"/>
        <source>elapsed %1:%2:%3</source>
        <translation>elapsed %1:%2:%3</translation>
    </message>
    <message>
        <location filename="../ui/session_status_bar.cpp" line="41"/>
        <source>The rig in use</source>
        <translation>The rig in use</translation>
    </message>
    <message>
        <location filename="../ui/session_status_bar.cpp" line="42"/>
        <source>Whether the rig is open and streaming</source>
        <translation>Whether the rig is open and streaming</translation>
    </message>
    <message>
        <location filename="../ui/session_status_bar.cpp" line="43"/>
        <source>Samples received per second (real time)</source>
        <translation>Samples received per second (real time)</translation>
    </message>
    <message>
        <location filename="../ui/session_status_bar.cpp" line="44"/>
        <source>Frames lost (gaps and resyncs) and frames rejected by their CRC</source>
        <translation>Frames lost (gaps and resyncs) and frames rejected by their CRC</translation>
    </message>
    <message>
        <location filename="../ui/session_status_bar.cpp" line="45"/>
        <source>Recording state</source>
        <translation>Recording state</translation>
    </message>
    <message>
        <location filename="../ui/session_status_bar.cpp" line="46"/>
        <source>Time since the recording started, or since connecting</source>
        <translation>Time since the recording started, or since connecting</translation>
    </message>
</context>
<context>
    <name>finlab::ui::SessionsBrowser</name>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="129"/>
        <source>Skipped: %1</source>
        <translation>Skipped: %1</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="136"/>
        <source>recording</source>
        <translation>recording</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="137"/>
        <source>sweep</source>
        <translation>sweep</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="138"/>
        <source>step test</source>
        <translation>step test</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="139"/>
        <source>modulated sweep</source>
        <translation>modulated sweep</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="140"/>
        <source>tracking run</source>
        <translation>tracking run</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="148"/>
        <source>%1 of %2 tests</source>
        <translation>%1 of %2 tests</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="148"/>
        <source>%1 tests done</source>
        <translation>%1 tests done</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="151"/>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="152"/>
        <source>%1 min</source>
        <translation>%1 min</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="168"/>
        <source>complete</source>
        <translation>complete</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="168"/>
        <source>interrupted</source>
        <translation>interrupted</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="259"/>
        <location filename="../ui/sessions/sessions_browser.cpp" line="324"/>
        <source>Notes</source>
        <translation>Notes</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="265"/>
        <source>Notes saved in %1</source>
        <translation>Notes saved in %1</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="272"/>
        <source>no session selected</source>
        <translation>no session selected</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="287"/>
        <source>Save the session&apos;s report</source>
        <translation>Save the session&apos;s report</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="287"/>
        <source>PDF (*.pdf)</source>
        <translation>PDF (*.pdf)</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="293"/>
        <source>Report written to %1 (pages: %2)</source>
        <translation>Report written to %1 (pages: %2)</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="295"/>
        <source>Report</source>
        <translation>Report</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="300"/>
        <source>Add a sessions folder</source>
        <translation>Add a sessions folder</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="321"/>
        <source>No sessions folder: choose one in the Recording panel or add one.</source>
        <translation>No sessions folder: choose one in the Recording panel or add one.</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="322"/>
        <source>Sessions in: %1</source>
        <translation>Sessions in: %1</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="324"/>
        <source>Date/time</source>
        <translation>Date/time</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="324"/>
        <source>Kind</source>
        <translation>Kind</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="324"/>
        <source>Fin</source>
        <translation>Fin</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="324"/>
        <source>Rig</source>
        <translation>Rig</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="324"/>
        <source>Tests / duration</source>
        <translation>Tests / duration</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="324"/>
        <source>Status</source>
        <translation>Status</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="324"/>
        <source>Folder</source>
        <translation>Folder</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="325"/>
        <source>Add folder…</source>
        <translation>Add folder…</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="326"/>
        <source>List the sessions of another folder too</source>
        <translation>List the sessions of another folder too</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="327"/>
        <source>Refresh</source>
        <translation>Refresh</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="328"/>
        <source>Read the sessions folders again</source>
        <translation>Read the sessions folders again</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="329"/>
        <source>Free text saved as notes.txt in the session&apos;s folder</source>
        <translation>Free text saved as notes.txt in the session&apos;s folder</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="330"/>
        <source>Open</source>
        <translation>Open</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="331"/>
        <source>Show the session&apos;s samples in the main plots (double-click does the same)</source>
        <translation>Show the session&apos;s samples in the main plots (double-click does the same)</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="332"/>
        <source>Models…</source>
        <translation>Models…</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="333"/>
        <source>Fit and view the models of this session</source>
        <translation>Fit and view the models of this session</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="334"/>
        <source>Report…</source>
        <translation>Report…</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="335"/>
        <source>Write a PDF report of the session: metadata, notes, plots and tables</source>
        <translation>Write a PDF report of the session: metadata, notes, plots and tables</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="336"/>
        <source>Compare fins</source>
        <translation>Compare fins</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="337"/>
        <source>Put the selected sweeps side by side in the fin table</source>
        <translation>Put the selected sweeps side by side in the fin table</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="338"/>
        <source>Notes of the selected session:</source>
        <translation>Notes of the selected session:</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="339"/>
        <source>Save notes</source>
        <translation>Save notes</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="340"/>
        <source>Write the notes into the session&apos;s notes.txt</source>
        <translation>Write the notes into the session&apos;s notes.txt</translation>
    </message>
</context>
<context>
    <name>finlab::ui::SessionsWindow</name>
    <message>
        <location filename="../ui/sessions/sessions_window.cpp" line="53"/>
        <location filename="../ui/sessions/sessions_window.cpp" line="71"/>
        <source>Fin comparison</source>
        <translation>Fin comparison</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_window.cpp" line="69"/>
        <source>FinLab — Sessions</source>
        <translation>FinLab — Sessions</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_window.cpp" line="70"/>
        <source>Sessions</source>
        <translation>Sessions</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_window.cpp" line="73"/>
        <source>Show more tabs</source>
        <translation>Show more tabs</translation>
    </message>
</context>
<context>
    <name>finlab::ui::StatsPanel</name>
    <message>
        <location filename="../ui/stats_panel.cpp" line="48"/>
        <source>The polar view has no cursors; pick a time plot for statistics</source>
        <translation>The polar view has no cursors; pick a time plot for statistics</translation>
    </message>
    <message>
        <location filename="../ui/stats_panel.cpp" line="67"/>
        <source>Cursor 1: %1 s · cursor 2: %2 s · Δt = %3 s</source>
        <translation>Cursor 1: %1 s · cursor 2: %2 s · Δt = %3 s</translation>
    </message>
    <message>
        <location filename="../ui/stats_panel.cpp" line="69"/>
        <source>Click a plot for cursor 1, shift+click for cursor 2</source>
        <translation>Click a plot for cursor 1, shift+click for cursor 2</translation>
    </message>
    <message>
        <location filename="../ui/stats_panel.cpp" line="83"/>
        <source>Series</source>
        <translation>Series</translation>
    </message>
    <message>
        <location filename="../ui/stats_panel.cpp" line="83"/>
        <source>Mean</source>
        <translation>Mean</translation>
    </message>
    <message>
        <location filename="../ui/stats_panel.cpp" line="83"/>
        <source>SD</source>
        <translation>SD</translation>
    </message>
    <message>
        <location filename="../ui/stats_panel.cpp" line="83"/>
        <source>Min</source>
        <translation>Min</translation>
    </message>
    <message>
        <location filename="../ui/stats_panel.cpp" line="83"/>
        <source>Max</source>
        <translation>Max</translation>
    </message>
    <message>
        <location filename="../ui/stats_panel.cpp" line="83"/>
        <source>Cursor 1</source>
        <translation>Cursor 1</translation>
    </message>
    <message>
        <location filename="../ui/stats_panel.cpp" line="83"/>
        <source>Δ 2−1</source>
        <translation>Δ 2−1</translation>
    </message>
    <message>
        <location filename="../ui/stats_panel.cpp" line="84"/>
        <source>Statistics of the data visible in the active plot, and the values at the cursors</source>
        <translation>Statistics of the data visible in the active plot, and the values at the cursors</translation>
    </message>
    <message>
        <location filename="../ui/stats_panel.cpp" line="85"/>
        <source>Time between the two cursors</source>
        <translation>Time between the two cursors</translation>
    </message>
    <message>
        <location filename="../ui/stats_panel.cpp" line="86"/>
        <source>The active plot</source>
        <translation>The active plot</translation>
    </message>
</context>
<context>
    <name>finlab::ui::SweepPlanPage</name>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="37"/>
        <source>Plan</source>
        <translation>Plan</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="38"/>
        <source>Choose a built-in plan or set the ranges; the rig&apos;s limits leave out the points they forbid.</source>
        <translation>Choose a built-in plan or set the ranges; the rig&apos;s limits leave out the points they forbid.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="41"/>
        <source>Custom</source>
        <translation>Custom</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="45"/>
        <source>Grid: every allowed point</source>
        <translation>Grid: every allowed point</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="46"/>
        <source>Adaptive: coarse scan, then refine</source>
        <translation>Adaptive: coarse scan, then refine</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="48"/>
        <source>Serpentine</source>
        <translation>Serpentine</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="49"/>
        <source>Raster</source>
        <translation>Raster</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="51"/>
        <source>Ranges</source>
        <translation>Ranges</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="53"/>
        <source>from</source>
        <translation>from</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="53"/>
        <source>to</source>
        <translation>to</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="53"/>
        <source>step</source>
        <translation>step</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="56"/>
        <source>Amplitude a</source>
        <translation>Amplitude a</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="56"/>
        <source>Offset b</source>
        <translation>Offset b</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="56"/>
        <source>Frequency f</source>
        <translation>Frequency f</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="62"/>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="82"/>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="90"/>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="91"/>
        <source> Hz</source>
        <translation> Hz</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="62"/>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="79"/>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="80"/>
        <source> deg</source>
        <translation> deg</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="71"/>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="97"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="72"/>
        <source>Each test</source>
        <translation>Each test</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="74"/>
        <source>Measured cycles:</source>
        <translation>Measured cycles:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="75"/>
        <source>Settling cycles:</source>
        <translation>Settling cycles:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="76"/>
        <source>Settle at least:</source>
        <translation>Settle at least:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="77"/>
        <source>Order:</source>
        <translation>Order:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="81"/>
        <source> deg·Hz</source>
        <translation> deg·Hz</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="83"/>
        <source>Limits (the plan may be stricter than the rig, never looser)</source>
        <translation>Limits (the plan may be stricter than the rig, never looser)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="85"/>
        <source>|b| at most:</source>
        <translation>|b| at most:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="86"/>
        <source>a + |b| at most:</source>
        <translation>a + |b| at most:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="87"/>
        <source>a · f at most:</source>
        <translation>a · f at most:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="88"/>
        <source>f at most:</source>
        <translation>f at most:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="92"/>
        <source>Adaptive design</source>
        <translation>Adaptive design</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="94"/>
        <source>Coarse frequency step:</source>
        <translation>Coarse frequency step:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="95"/>
        <source>Refine around the best f by ±:</source>
        <translation>Refine around the best f by ±:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="98"/>
        <source>Write every sample (samples.csv)</source>
        <translation>Write every sample (samples.csv)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="101"/>
        <source>Browse…</source>
        <translation>Browse…</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="106"/>
        <source>Session</source>
        <translation>Session</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="108"/>
        <source>Folder:</source>
        <translation>Folder:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="109"/>
        <source>Tare before the first test:</source>
        <translation>Tare before the first test:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="117"/>
        <source>Preset:</source>
        <translation>Preset:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="118"/>
        <source>Strategy:</source>
        <translation>Strategy:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="192"/>
        <source>Resuming the session in %1 (tests done: %2). The plan is the session&apos;s own.</source>
        <translation>Resuming the session in %1 (tests done: %2). The plan is the session&apos;s own.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="212"/>
        <source>The preset %1 does not fit this rig: %2</source>
        <translation>The preset %1 does not fit this rig: %2</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="221"/>
        <source>Session folder</source>
        <translation>Session folder</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="258"/>
        <source>No rig is connected: connect one in the Rig panel first.</source>
        <translation>No rig is connected: connect one in the Rig panel first.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="260"/>
        <source>Another experiment is running: wait for it to end or abort it first.</source>
        <translation>Another experiment is running: wait for it to end or abort it first.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="266"/>
        <source>The plan is refused: %1</source>
        <translation>The plan is refused: %1</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="269"/>
        <source>Folder: give the session folder.</source>
        <translation>Folder: give the session folder.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="271"/>
        <source>Folder: %1 already holds a session (continue it with Experiments &gt; Resume a session…).</source>
        <translation>Folder: %1 already holds a session (continue it with Experiments &gt; Resume a session…).</translation>
    </message>
</context>
<context>
    <name>finlab::ui::SweepPreviewPage</name>
    <message>
        <location filename="../ui/wizards/sweep_preview_page.cpp" line="19"/>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_preview_page.cpp" line="26"/>
        <source>Preview</source>
        <translation>Preview</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_preview_page.cpp" line="27"/>
        <source>The tests the plan asks for, over the a–f plane for each offset b.</source>
        <translation>The tests the plan asks for, over the a–f plane for each offset b.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_preview_page.cpp" line="38"/>
        <source>Run</source>
        <translation>Run</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_preview_page.cpp" line="50"/>
        <source>&lt;b&gt;%1&lt;/b&gt; (adaptive): at most &lt;b&gt;%2&lt;/b&gt; tests, %3 known now and up to %4 chosen from the results.</source>
        <translation>&lt;b&gt;%1&lt;/b&gt; (adaptive): at most &lt;b&gt;%2&lt;/b&gt; tests, %3 known now and up to %4 chosen from the results.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_preview_page.cpp" line="52"/>
        <source>&lt;b&gt;%1&lt;/b&gt; (grid): &lt;b&gt;%2&lt;/b&gt; tests.</source>
        <translation>&lt;b&gt;%1&lt;/b&gt; (grid): &lt;b&gt;%2&lt;/b&gt; tests.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_preview_page.cpp" line="54"/>
        <source>%1 already done in the session.</source>
        <translation>%1 already done in the session.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_preview_page.cpp" line="56"/>
        <source>Estimated tank time: &lt;b&gt;%1&lt;/b&gt; (%2 measured cycles, at least %3 settling cycles or %4 s per test).</source>
        <translation>Estimated tank time: &lt;b&gt;%1&lt;/b&gt; (%2 measured cycles, at least %3 settling cycles or %4 s per test).</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_preview_page.cpp" line="61"/>
        <source>Session folder: %1</source>
        <translation>Session folder: %1</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_preview_page.cpp" line="82"/>
        <source>b = %1 deg</source>
        <translation>b = %1 deg</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_preview_page.cpp" line="83"/>
        <source>f (Hz)</source>
        <translation>f (Hz)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_preview_page.cpp" line="83"/>
        <source>a (deg)</source>
        <translation>a (deg)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_preview_page.cpp" line="85"/>
        <source>planned (%1)</source>
        <translation>planned (%1)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_preview_page.cpp" line="85"/>
        <source>done (%1)</source>
        <translation>done (%1)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_preview_page.cpp" line="87"/>
        <source>b = %1°</source>
        <translation>b = %1°</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_preview_page.cpp" line="90"/>
        <source>The adaptive design chooses its later tests from the results; only the known ones are drawn.</source>
        <translation>The adaptive design chooses its later tests from the results; only the known ones are drawn.</translation>
    </message>
</context>
<context>
    <name>finlab::ui::SweepResultsPage</name>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="26"/>
        <source>Results</source>
        <translation>Results</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="38"/>
        <source>Export results CSV…</source>
        <translation>Export results CSV…</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="39"/>
        <source>Export heatmaps…</source>
        <translation>Export heatmaps…</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="45"/>
        <source>Offset b:</source>
        <translation>Offset b:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="71"/>
        <source>&lt;b&gt;%1 tests&lt;/b&gt;, tank time %2. &lt;b&gt;Best regime&lt;/b&gt; (★): a = %3 deg, b = %4 deg, f = %5 Hz, forward %6 N. Negative forward force in %7 % of the tests.</source>
        <translation>&lt;b&gt;%1 tests&lt;/b&gt;, tank time %2. &lt;b&gt;Best regime&lt;/b&gt; (★): a = %3 deg, b = %4 deg, f = %5 Hz, forward %6 N. Negative forward force in %7 % of the tests.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="82"/>
        <source>not tested</source>
        <translation>not tested</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="83"/>
        <source>yes (r = %1)</source>
        <translation>yes (r = %1)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="84"/>
        <source>no (r = %1)</source>
        <translation>no (r = %1)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="86"/>
        <source>&lt;b&gt;Controllable&lt;/b&gt; (dashed outline): f = %1 Hz (band %2–%3 Hz), a from %4 to %5 deg, slope %6 N/deg; side force follows b: %7.</source>
        <translation>&lt;b&gt;Controllable&lt;/b&gt; (dashed outline): f = %1 Hz (band %2–%3 Hz), a from %4 to %5 deg, slope %6 N/deg; side force follows b: %7.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="91"/>
        <source>&lt;b&gt;Controllable&lt;/b&gt;: no frequency qualifies.</source>
        <translation>&lt;b&gt;Controllable&lt;/b&gt;: no frequency qualifies.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="100"/>
        <source>%1 deg</source>
        <translation>%1 deg</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="138"/>
        <source>Mean forward force, b = %1 deg</source>
        <translation>Mean forward force, b = %1 deg</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="138"/>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="139"/>
        <source>f (Hz)</source>
        <translation>f (Hz)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="138"/>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="139"/>
        <source>a (deg)</source>
        <translation>a (deg)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="138"/>
        <source>forward (N)</source>
        <translation>forward (N)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="139"/>
        <source>Mean side force, b = %1 deg</source>
        <translation>Mean side force, b = %1 deg</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="139"/>
        <source>lateral (N)</source>
        <translation>lateral (N)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="184"/>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="189"/>
        <source>Export results CSV</source>
        <translation>Export results CSV</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="186"/>
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="195"/>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="198"/>
        <source>Export heatmaps</source>
        <translation>Export heatmaps</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="195"/>
        <source>Images (*.png *.svg)</source>
        <translation>Images (*.png *.svg)</translation>
    </message>
</context>
<context>
    <name>finlab::ui::SweepRunPage</name>
    <message>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="23"/>
        <source>Run</source>
        <translation>Run</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="24"/>
        <source>Each test settles, then its forward and side force are averaged over whole cycles and journalled.</source>
        <translation>Each test settles, then its forward and side force are averaged over whole cycles and journalled.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="29"/>
        <source>%v of %m tests</source>
        <translation>%v of %m tests</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="30"/>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="114"/>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="162"/>
        <source>Pause</source>
        <translation>Pause</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="31"/>
        <source>Abort</source>
        <translation>Abort</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="34"/>
        <source>Forward force of the test in progress</source>
        <translation>Forward force of the test in progress</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="36"/>
        <source>forward (N)</source>
        <translation>forward (N)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="37"/>
        <source>cycle mean (N)</source>
        <translation>cycle mean (N)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="38"/>
        <source>t (s)</source>
        <translation>t (s)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="38"/>
        <source>N</source>
        <translation>N</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="81"/>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="106"/>
        <source>Cannot start: %1</source>
        <translation>Cannot start: %1</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="116"/>
        <source>Taring and starting in %1…</source>
        <translation>Taring and starting in %1…</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="126"/>
        <source>%1 of %2 tests; tank time %3, about %4 left.</source>
        <translation>%1 of %2 tests; tank time %3, about %4 left.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="132"/>
        <source>Last: a %1, b %2, f %3 → forward %4 N, lateral %5 N.</source>
        <translation>Last: a %1, b %2, f %3 → forward %4 N, lateral %5 N.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="140"/>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="166"/>
        <source>Paused: the tail is centred.</source>
        <translation>Paused: the tail is centred.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="150"/>
        <source>Commanded now: a = %1 deg, b = %2 deg, f = %3 Hz</source>
        <translation>Commanded now: a = %1 deg, b = %2 deg, f = %3 Hz</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="165"/>
        <source>Resume</source>
        <translation>Resume</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="187"/>
        <source>The sweep failed: %1. The tail is centred; %2 tests are kept in %3.</source>
        <translation>The sweep failed: %1. The tail is centred; %2 tests are kept in %3.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="190"/>
        <source>Interrupted after %1 tests; the tail is centred. Continue with Experiments &gt; Resume a session… or: finlab sweep --out %2 --resume</source>
        <translation>Interrupted after %1 tests; the tail is centred. Continue with Experiments &gt; Resume a session… or: finlab sweep --out %2 --resume</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="197"/>
        <source>Completed: %1 tests in %2.</source>
        <translation>Completed: %1 tests in %2.</translation>
    </message>
</context>
<context>
    <name>finlab::ui::SweepWizard</name>
    <message>
        <location filename="../ui/wizards/sweep_wizard.cpp" line="18"/>
        <source>Sweep</source>
        <translation>Sweep</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_wizard.cpp" line="38"/>
        <source>Connect the rig the session was recorded on first.</source>
        <translation>Connect the rig the session was recorded on first.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_wizard.cpp" line="55"/>
        <source>%1/metadata.json: the session was started with %2 = %3, the connected rig has %4; connect the same rig to resume it.</source>
        <translation>%1/metadata.json: the session was started with %2 = %3, the connected rig has %4; connect the same rig to resume it.</translation>
    </message>
</context>
<context>
    <name>finlab::ui::TailPanel</name>
    <message>
        <location filename="../ui/tail_panel.cpp" line="124"/>
        <source>Largest a at b = %1°, f = %2 Hz: %3° (a + |b| ≤ %4°, a·f ≤ %5 °·Hz)</source>
        <translation>Largest a at b = %1°, f = %2 Hz: %3° (a + |b| ≤ %4°, a·f ≤ %5 °·Hz)</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="140"/>
        <source>Refused: %1</source>
        <translation>Refused: %1</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="143"/>
        <source>Flapping: a = %1°, b = %2°, f = %3 Hz</source>
        <translation>Flapping: a = %1°, b = %2°, f = %3 Hz</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="150"/>
        <source>Tail centred</source>
        <translation>Tail centred</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="159"/>
        <source>Apply</source>
        <translation>Apply</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="159"/>
        <source>Start flapping</source>
        <translation>Start flapping</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="174"/>
        <source>a [deg]</source>
        <translation>a [deg]</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="175"/>
        <source>b [deg]</source>
        <translation>b [deg]</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="176"/>
        <source>f [Hz]</source>
        <translation>f [Hz]</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="177"/>
        <source>Amplitude of the tail&apos;s oscillation</source>
        <translation>Amplitude of the tail&apos;s oscillation</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="179"/>
        <source>Offset of the oscillation: steers the robot left or right</source>
        <translation>Offset of the oscillation: steers the robot left or right</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="181"/>
        <source>Flapping frequency</source>
        <translation>Flapping frequency</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="183"/>
        <source>The rig&apos;s limits for the current offset and frequency</source>
        <translation>The rig&apos;s limits for the current offset and frequency</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="184"/>
        <source>Why the rig would refuse this command</source>
        <translation>Why the rig would refuse this command</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="185"/>
        <source>Stop flapping</source>
        <translation>Stop flapping</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="186"/>
        <source>Stop flapping and centre the tail</source>
        <translation>Stop flapping and centre the tail</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="187"/>
        <source>Send a, b, f to the tail (phase-continuous when already flapping)</source>
        <translation>Send a, b, f to the tail (phase-continuous when already flapping)</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="188"/>
        <source>Tow speed</source>
        <translation>Tow speed</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="189"/>
        <source>Speed at which the UR5 tows the rig, written into the recording&apos;s parameters</source>
        <translation>Speed at which the UR5 tows the rig, written into the recording&apos;s parameters</translation>
    </message>
</context>
</TS>
