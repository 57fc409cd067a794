<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en_US">
<context>
    <name>finlab::ui::ChartView</name>
    <message>
        <location filename="../ui/plot/chart_view.cpp" line="36"/>
        <source>%1: the file name must end in .png, .svg or .pdf</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plot/chart_view.cpp" line="40"/>
        <source>%1: the size %2 x %3 is outside 16..20000 pixels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plot/chart_view.cpp" line="82"/>
        <source>%1: cannot write the image</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>finlab::ui::ExportDialog</name>
    <message>
        <location filename="../ui/export_dialog.cpp" line="16"/>
        <source>Export plot image</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="16"/>
        <source>Export plot data</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="18"/>
        <source>File to write: .png, .svg or .pdf</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="18"/>
        <source>CSV file to write</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="19"/>
        <source>Browse…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="20"/>
        <source>Choose the file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="22"/>
        <source>Images (*.png *.svg *.pdf)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="22"/>
        <source>CSV files (*.csv)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="31"/>
        <source>File:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="37"/>
        <source> px</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="41"/>
        <source>Width of the image (points for PDF)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="42"/>
        <source>Height of the image (points for PDF)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="43"/>
        <source>Width:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="44"/>
        <source>Height:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="46"/>
        <source>Visible range</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="47"/>
        <source>Whole history</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="49"/>
        <source>Only the rows inside the plot&apos;s time axis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="50"/>
        <source>Every row the plot holds</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="51"/>
        <source>Rows:</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>finlab::ui::MainWindow</name>
    <message>
        <location filename="../ui/main_window.cpp" line="63"/>
        <source>Rig error, tail centred: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="184"/>
        <source>Stopped: tail centred</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="212"/>
        <location filename="../ui/main_window.cpp" line="225"/>
        <source>Saved %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="214"/>
        <location filename="../ui/main_window.cpp" line="227"/>
        <source>Export</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="253"/>
        <location filename="../ui/main_window.cpp" line="337"/>
        <source>About FinLab</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="254"/>
        <source>&lt;h3&gt;FinLab&lt;/h3&gt;&lt;p&gt;Identifying and controlling the thrust of a fish-inspired robot&apos;s flapping tail on a force-sensor rig.&lt;/p&gt;&lt;p&gt;%1&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="312"/>
        <source>FinLab — %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="312"/>
        <source>FinLab</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="313"/>
        <source>Rig</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="313"/>
        <source>Tail</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="313"/>
        <source>Recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="313"/>
        <source>Force vector</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="313"/>
        <source>Statistics</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="316"/>
        <source>&amp;File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="316"/>
        <source>&amp;Rig</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="316"/>
        <source>&amp;Tail</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="316"/>
        <source>&amp;View</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="316"/>
        <source>&amp;Settings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="316"/>
        <source>&amp;Help</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="319"/>
        <source>&amp;Language</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="325"/>
        <source>STOP</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="325"/>
        <source>Stop flapping and centre the tail (Esc)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="326"/>
        <source>Disconnect</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="326"/>
        <source>Connect</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="327"/>
        <source>Connect to the rig chosen in the Rig panel, or disconnect (Ctrl+K)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="328"/>
        <source>Tare</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="328"/>
        <source>Zero the sensor with the tail held still (Ctrl+T)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="329"/>
        <source>Start flapping</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="329"/>
        <source>Send a, b, f from the Tail panel (F5)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="330"/>
        <source>Record</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="330"/>
        <source>Start or stop recording into a session folder (Ctrl+R)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="331"/>
        <source>Open recording…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="331"/>
        <source>Open a recorded CSV and replay it (Ctrl+O)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="332"/>
        <source>Export plot image…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="332"/>
        <source>Save the active plot as PNG, SVG or PDF (Ctrl+E)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="333"/>
        <source>Export plot data…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="333"/>
        <source>Save the data of the active plot as CSV (Ctrl+Shift+E)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="334"/>
        <source>Pause plots</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="334"/>
        <source>Freeze or resume the plots (Space)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="335"/>
        <source>Follow latest</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="335"/>
        <source>Undo zoom and pan (Home)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="336"/>
        <source>Quit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="336"/>
        <source>Centre the tail, close the rig and quit (Ctrl+Q)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="337"/>
        <source>Versions of FinLab and its libraries (F1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="338"/>
        <source>System language</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="338"/>
        <source>Follow the system&apos;s language</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="341"/>
        <source>Stop</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>finlab::ui::PlotView</name>
    <message>
        <location filename="../ui/plot/plot_view.cpp" line="229"/>
        <source>%1: the plot has no data</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>finlab::ui::PlotsPanel</name>
    <message>
        <location filename="../ui/plots_panel.cpp" line="143"/>
        <source>Time window:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="144"/>
        <source>5 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="144"/>
        <source>10 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="144"/>
        <source>30 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="144"/>
        <source>1 min</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="144"/>
        <source>5 min</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="144"/>
        <source>30 min</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="144"/>
        <source>Whole history</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="147"/>
        <source>How much of the latest data the plots show</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="148"/>
        <source>Pause</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="149"/>
        <source>Freeze the plots to read them; acquisition and recording go on (Space)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="150"/>
        <source>Follow</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="151"/>
        <source>Undo zoom and pan and follow the latest data again (Home)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="152"/>
        <source>Export image…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="153"/>
        <source>Save the active plot as PNG, SVG or PDF at a chosen size</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="154"/>
        <source>Export data…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="155"/>
        <source>Save the data behind the active plot (visible range or all) as CSV</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="156"/>
        <source>wheel: zoom · drag: pan · click / shift+click: cursors</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="157"/>
        <source>t [s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="158"/>
        <source>Raw forces</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="159"/>
        <location filename="../ui/plots_panel.cpp" line="163"/>
        <source>force [N]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="160"/>
        <source>Raw torques</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="161"/>
        <source>torque [N·m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="162"/>
        <source>Forward and lateral force</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="164"/>
        <source>Commanded tail angle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="165"/>
        <source>θ [deg]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="166"/>
        <source>forward</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="166"/>
        <source>lateral</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="166"/>
        <source>forward, cycle mean</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="166"/>
        <source>lateral, cycle mean</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="167"/>
        <source>θ commanded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="168"/>
        <source>Cycle-mean force vector</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="169"/>
        <source>latest cycle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="169"/>
        <source>cycle means in the window</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="169"/>
        <source>|F| [N]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="171"/>
        <source>Click to make this the active plot (statistics, export)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>finlab::ui::PolarView</name>
    <message>
        <location filename="../ui/plot/polar_view.cpp" line="117"/>
        <source>%1: the plot has no data</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>finlab::ui::RecordingPanel</name>
    <message>
        <location filename="../ui/recording_panel.cpp" line="57"/>
        <source>Folder for recording sessions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="68"/>
        <source>Open a recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="69"/>
        <source>CSV files (*.csv);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="87"/>
        <source>Cannot record: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="90"/>
        <source>Recording into %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="100"/>
        <source>Recording stopped with an error: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="103"/>
        <source>Recorded %1 samples to %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="111"/>
        <source>Cannot open: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="114"/>
        <source>Replaying %1 (%2 samples)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="122"/>
        <source>Stop recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="122"/>
        <source>Record</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="128"/>
        <source>Recording: %1 samples in %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="130"/>
        <source>Replay of %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="132"/>
        <source>Not recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="144"/>
        <source>Sessions folder:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="145"/>
        <source>Each recording gets its own folder in here, named after its start time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="146"/>
        <source>Browse…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="147"/>
        <source>Choose the folder for recording sessions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="148"/>
        <source>Notes:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="149"/>
        <source>Free text saved as notes.txt next to the samples (editable while recording)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="150"/>
        <source>Open recording…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="151"/>
        <source>Open a recorded samples CSV and replay it through the plots (Ctrl+O)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="152"/>
        <source>Start or stop recording every sample into a new session folder (Ctrl+R)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="153"/>
        <source>What is being recorded or replayed</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>finlab::ui::RigPanel</name>
    <message>
        <location filename="../ui/rig_panel.cpp" line="115"/>
        <source>Taring: the tail is held still for 2 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="119"/>
        <source>Tare done</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="119"/>
        <source>Tare failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="169"/>
        <source>Choose the FT300&apos;s serial port first</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="174"/>
        <source>Cannot connect: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="177"/>
        <source>Connected: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="192"/>
        <location filename="../ui/rig_panel.cpp" line="263"/>
        <source>(none)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="201"/>
        <source>Not connected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="205"/>
        <source>Stream: %1 frames, %2 frames/s, %3 CRC errors, %4 resyncs, %5 gaps</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="227"/>
        <source>Disconnect</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="227"/>
        <source>Connect</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="233"/>
        <source>Sensor and rig:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="246"/>
        <source>Rig:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="247"/>
        <source>Simulated tank</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="248"/>
        <source>Hardware (FT300, servo, UR5)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="249"/>
        <source>The simulated tank rig, or the hardware on serial ports and the network</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="250"/>
        <source>Simulator</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="251"/>
        <source>Fin:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="252"/>
        <source>The fin design the simulated tank reproduces (the paper&apos;s fin table)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="253"/>
        <source>Seed:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="254"/>
        <source>Seed of the simulated sensor noise: the same seed gives the same run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="255"/>
        <source>Speed:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="256"/>
        <source>How much faster than real time the simulated rig runs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="257"/>
        <source>Hardware</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="258"/>
        <source>FT300 port:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="259"/>
        <source>Serial port of the Robotiq FT300 force-torque sensor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="260"/>
        <source>Servo port:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="261"/>
        <source>Serial port of the Arduino driving the tail servo (none: sensor only)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="264"/>
        <source>UR5 host:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="265"/>
        <source>none</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="266"/>
        <source>Host name or address of the UR5 arm that tows the rig (empty: no tow)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="267"/>
        <source>Open the rig and start acquiring, or centre the tail and close it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="268"/>
        <source>Tare</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="269"/>
        <source>Hold the tail still for 2 s and take the mean as the sensor&apos;s zero</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="270"/>
        <source>What the rig reports about itself; written into every recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="271"/>
        <source>Frames received, rate, and frames lost to CRC errors, resyncs or gaps</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>finlab::ui::SessionStatusBar</name>
    <message>
        <location filename="../ui/session_status_bar.cpp" line="30"/>
        <source>Simulated rig</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/session_status_bar.cpp" line="30"/>
        <source>Hardware rig: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/session_status_bar.cpp" line="31"/>
        <source>No rig</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/session_status_bar.cpp" line="31"/>
        <source>Replay</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/session_status_bar.cpp" line="32"/>
        <source>connected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/session_status_bar.cpp" line="32"/>
        <source>disconnected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/session_status_bar.cpp" line="34"/>
        <source>%1 samples/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/session_status_bar.cpp" line="35"/>
        <source>dropped %1 · CRC errors %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/session_status_bar.cpp" line="36"/>
        <source>● recording (%1 samples)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/session_status_bar.cpp" line="36"/>
        <source>not recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/session_status_bar.cpp" line="39"/>
        <source>elapsed %1:%2:%3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/session_status_bar.cpp" line="40"/>
        <source>The rig in use</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/session_status_bar.cpp" line="41"/>
        <source>Whether the rig is open and streaming</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/session_status_bar.cpp" line="42"/>
        <source>Samples received per second (real time)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/session_status_bar.cpp" line="43"/>
        <source>Frames lost (gaps and resyncs) and frames rejected by their CRC</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/session_status_bar.cpp" line="44"/>
        <source>Recording state</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/session_status_bar.cpp" line="45"/>
        <source>Time since the recording started, or since connecting</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>finlab::ui::StatsPanel</name>
    <message>
        <location filename="../ui/stats_panel.cpp" line="43"/>
        <source>The polar view has no cursors; pick a time plot for statistics</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/stats_panel.cpp" line="62"/>
        <source>Cursor 1: %1 s · cursor 2: %2 s · Δt = %3 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/stats_panel.cpp" line="64"/>
        <source>Click a plot for cursor 1, shift+click for cursor 2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/stats_panel.cpp" line="78"/>
        <source>Series</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/stats_panel.cpp" line="78"/>
        <source>Mean</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/stats_panel.cpp" line="78"/>
        <source>SD</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/stats_panel.cpp" line="78"/>
        <source>Min</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/stats_panel.cpp" line="78"/>
        <source>Max</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/stats_panel.cpp" line="78"/>
        <source>At cursor 1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/stats_panel.cpp" line="78"/>
        <source>Δ (2 − 1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/stats_panel.cpp" line="79"/>
        <source>Statistics of the data visible in the active plot, and the values at the cursors</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/stats_panel.cpp" line="80"/>
        <source>Time between the two cursors</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/stats_panel.cpp" line="81"/>
        <source>The active plot</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>finlab::ui::TailPanel</name>
    <message>
        <location filename="../ui/tail_panel.cpp" line="124"/>
        <source>Largest a at b = %1°, f = %2 Hz: %3° (a + |b| ≤ %4°, a·f ≤ %5 °·Hz)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="138"/>
        <source>Refused: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="141"/>
        <source>Flapping: a = %1°, b = %2°, f = %3 Hz</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="148"/>
        <source>Tail centred</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="157"/>
        <source>Apply</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="157"/>
        <source>Start flapping</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="172"/>
        <source>a [deg]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="173"/>
        <source>b [deg]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="174"/>
        <source>f [Hz]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="175"/>
        <source>Amplitude of the tail&apos;s oscillation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="177"/>
        <source>Offset of the oscillation: steers the robot left or right</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="179"/>
        <source>Flapping frequency</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="181"/>
        <source>The rig&apos;s limits for the current offset and frequency</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="182"/>
        <source>Why the rig would refuse this command</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="183"/>
        <source>Stop flapping</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="184"/>
        <source>Stop flapping and centre the tail</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="185"/>
        <source>Send a, b, f to the tail (phase-continuous when already flapping)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="186"/>
        <source>Tow speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="187"/>
        <source>Speed at which the UR5 tows the rig, written into the recording&apos;s parameters</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
