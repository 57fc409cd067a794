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
    <name>finlab::ui::MainWindow</name>
    <message>
        <location filename="../ui/main_window.cpp" line="81"/>
        <source>Rig error, tail centred: %1</source>
        <translation>Rig error, tail centred: %1</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="210"/>
        <source>Stopped: tail centred</source>
        <translation>Stopped: tail centred</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="238"/>
        <location filename="../ui/main_window.cpp" line="251"/>
        <source>Saved %1</source>
        <translation>Saved %1</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="240"/>
        <location filename="../ui/main_window.cpp" line="253"/>
        <source>Export</source>
        <translation>Export</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="289"/>
        <location filename="../ui/main_window.cpp" line="372"/>
        <source>About FinLab</source>
        <translation>About FinLab</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="290"/>
        <source>&lt;h3&gt;FinLab&lt;/h3&gt;&lt;p&gt;Identifying and controlling the thrust of a fish-inspired robot&apos;s flapping tail on a force-sensor rig.&lt;/p&gt;&lt;p&gt;%1&lt;/p&gt;</source>
        <translation>&lt;h3&gt;FinLab&lt;/h3&gt;&lt;p&gt;Identifying and controlling the thrust of a fish-inspired robot&apos;s flapping tail on a force-sensor rig.&lt;/p&gt;&lt;p&gt;%1&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="348"/>
        <source>FinLab — %1</source>
        <translation>FinLab — %1</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="348"/>
        <source>FinLab</source>
        <translation>FinLab</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="349"/>
        <source>Rig</source>
        <translation>Rig</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="349"/>
        <source>Tail</source>
        <translation>Tail</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="349"/>
        <source>Recording</source>
        <translation>Recording</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="349"/>
        <source>Force vector</source>
        <translation>Force vector</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="349"/>
        <source>Statistics</source>
        <translation>Statistics</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="352"/>
        <source>&amp;File</source>
        <translation>&amp;File</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="352"/>
        <source>&amp;Rig</source>
        <translation>&amp;Rig</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="352"/>
        <source>&amp;Tail</source>
        <translation>&amp;Tail</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="352"/>
        <source>&amp;View</source>
        <translation>&amp;View</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="352"/>
        <source>&amp;Help</source>
        <translation>&amp;Help</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="352"/>
        <source>&amp;Language</source>
        <translation>&amp;Language</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="360"/>
        <source>STOP</source>
        <translation>STOP</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="360"/>
        <source>Stop flapping and centre the tail (Esc)</source>
        <translation>Stop flapping and centre the tail (Esc)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="361"/>
        <source>Disconnect</source>
        <translation>Disconnect</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="361"/>
        <source>Connect</source>
        <translation>Connect</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="362"/>
        <source>Connect to the rig chosen in the Rig panel, or disconnect (Ctrl+K)</source>
        <translation>Connect to the rig chosen in the Rig panel, or disconnect (Ctrl+K)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="363"/>
        <source>Tare</source>
        <translation>Tare</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="363"/>
        <source>Zero the sensor with the tail held still (Ctrl+T)</source>
        <translation>Zero the sensor with the tail held still (Ctrl+T)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="364"/>
        <source>Start flapping</source>
        <translation>Start flapping</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="364"/>
        <source>Send a, b, f from the Tail panel (F5)</source>
        <translation>Send a, b, f from the Tail panel (F5)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="365"/>
        <source>Record</source>
        <translation>Record</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="365"/>
        <source>Start or stop recording into a session folder (Ctrl+R)</source>
        <translation>Start or stop recording into a session folder (Ctrl+R)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="366"/>
        <source>Open recording…</source>
        <translation>Open recording…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="366"/>
        <source>Open a recorded CSV and replay it (Ctrl+O)</source>
        <translation>Open a recorded CSV and replay it (Ctrl+O)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="367"/>
        <source>Export plot image…</source>
        <translation>Export plot image…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="367"/>
        <source>Save the active plot as PNG, SVG or PDF (Ctrl+E)</source>
        <translation>Save the active plot as PNG, SVG or PDF (Ctrl+E)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="368"/>
        <source>Export plot data…</source>
        <translation>Export plot data…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="368"/>
        <source>Save the data of the active plot as CSV (Ctrl+Shift+E)</source>
        <translation>Save the data of the active plot as CSV (Ctrl+Shift+E)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="369"/>
        <source>Pause plots</source>
        <translation>Pause plots</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="369"/>
        <source>Freeze or resume the plots (Space)</source>
        <translation>Freeze or resume the plots (Space)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="370"/>
        <source>Follow latest</source>
        <translation>Follow latest</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="370"/>
        <source>Undo zoom and pan (Home)</source>
        <translation>Undo zoom and pan (Home)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="371"/>
        <source>Quit</source>
        <translation>Quit</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="371"/>
        <source>Centre the tail, close the rig and quit (Ctrl+Q)</source>
        <translation>Centre the tail, close the rig and quit (Ctrl+Q)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="372"/>
        <source>Versions of FinLab and its libraries (F1)</source>
        <translation>Versions of FinLab and its libraries (F1)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="373"/>
        <source>Sessions…</source>
        <translation>Sessions…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="373"/>
        <source>Past sessions: open, report, compare fins (Ctrl+Shift+O)</source>
        <translation>Past sessions: open, report, compare fins (Ctrl+Shift+O)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="374"/>
        <source>System language</source>
        <translation>System language</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="374"/>
        <source>Follow the system&apos;s language</source>
        <translation>Follow the system&apos;s language</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="377"/>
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
