<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en_US">
<context>
    <name>OutageText</name>
    <message>
        <location filename="../ui/wizards/outage_text.cpp" line="10"/>
        <source>The rig has lost a device: %1. The tail is centred; the tare is taken again when it is back (waiting up to two minutes).</source>
        <translation>The rig has lost a device: %1. The tail is centred; the tare is taken again when it is back (waiting up to two minutes).</translation>
    </message>
    <message>
        <location filename="../ui/wizards/outage_text.cpp" line="12"/>
        <source>The rig has lost a device: %1. The tail is centred; the test in progress is run again when it is back (waiting up to two minutes).</source>
        <translation>The rig has lost a device: %1. The tail is centred; the test in progress is run again when it is back (waiting up to two minutes).</translation>
    </message>
    <message>
        <location filename="../ui/wizards/outage_text.cpp" line="20"/>
        <source>The device is back: taring again.</source>
        <translation>The device is back: taring again.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/outage_text.cpp" line="21"/>
        <source>The device is back: running the interrupted test again.</source>
        <translation>The device is back: running the interrupted test again.</translation>
    </message>
</context>
<context>
    <name>RunFolder</name>
    <message>
        <location filename="../ui/wizards/run_folder.cpp" line="16"/>
        <source>Folder: cannot create %1.</source>
        <translation>Folder: cannot create %1.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/run_folder.cpp" line="20"/>
        <source>Folder: %1 is there and is not a session&apos;s lock; remove it, or choose another folder.</source>
        <translation>Folder: %1 is there and is not a session&apos;s lock; remove it, or choose another folder.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/run_folder.cpp" line="23"/>
        <source>program</source>
        <translation>program</translation>
    </message>
    <message>
        <location filename="../ui/wizards/run_folder.cpp" line="24"/>
        <source>Folder: %1 is being written by another %2 (process %3 on %4); wait for it to end, or choose another folder.</source>
        <translation>Folder: %1 is being written by another %2 (process %3 on %4); wait for it to end, or choose another folder.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/run_folder.cpp" line="33"/>
        <source>Folder: %1 already holds a sweep; continue it with Experiments &gt; Resume a session…, or choose another folder.</source>
        <translation>Folder: %1 already holds a sweep; continue it with Experiments &gt; Resume a session…, or choose another folder.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/run_folder.cpp" line="37"/>
        <source>Folder: %1 already holds a session (%2); choose another folder.</source>
        <translation>Folder: %1 already holds a session (%2); choose another folder.</translation>
    </message>
</context>
<context>
    <name>finlab::ui::ChartView</name>
    <message>
        <location filename="../ui/plot/chart_view.cpp" line="53"/>
        <source>%1: the file name must end in .png, .svg or .pdf</source>
        <translation>%1: the file name must end in .png, .svg or .pdf</translation>
    </message>
    <message>
        <location filename="../ui/plot/chart_view.cpp" line="57"/>
        <source>%1: the size %2 x %3 is outside 16..20000 pixels</source>
        <translation>%1: the size %2 x %3 is outside 16..20000 pixels</translation>
    </message>
    <message>
        <location filename="../ui/plot/chart_view.cpp" line="92"/>
        <source>%1: cannot write the image</source>
        <translation>%1: cannot write the image</translation>
    </message>
</context>
<context>
    <name>finlab::ui::ExperimentsMenu</name>
    <message>
        <location filename="../ui/wizards/experiments_menu.cpp" line="35"/>
        <source>E&amp;xperiments</source>
        <translation>E&amp;xperiments</translation>
    </message>
    <message>
        <location filename="../ui/wizards/experiments_menu.cpp" line="36"/>
        <source>&amp;Sweep…</source>
        <translation>&amp;Sweep…</translation>
    </message>
    <message>
        <location filename="../ui/wizards/experiments_menu.cpp" line="37"/>
        <source>&amp;Resume a session…</source>
        <translation>&amp;Resume a session…</translation>
    </message>
    <message>
        <location filename="../ui/wizards/experiments_menu.cpp" line="38"/>
        <source>&amp;Modulated sweep…</source>
        <translation>&amp;Modulated sweep…</translation>
    </message>
    <message>
        <location filename="../ui/wizards/experiments_menu.cpp" line="39"/>
        <source>S&amp;tep test…</source>
        <translation>S&amp;tep test…</translation>
    </message>
    <message>
        <location filename="../ui/wizards/experiments_menu.cpp" line="56"/>
        <source>Resume a sweep session</source>
        <translation>Resume a sweep session</translation>
    </message>
    <message>
        <location filename="../ui/wizards/experiments_menu.cpp" line="62"/>
        <location filename="../ui/wizards/experiments_menu.cpp" line="72"/>
        <source>Resume a session</source>
        <translation>Resume a session</translation>
    </message>
    <message>
        <location filename="../ui/wizards/experiments_menu.cpp" line="63"/>
        <source>The sweep in %1 is complete: nothing is left to run. Its results open instead.</source>
        <translation>The sweep in %1 is complete: nothing is left to run. Its results open instead.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/experiments_menu.cpp" line="85"/>
        <source>Sweep results</source>
        <translation>Sweep results</translation>
    </message>
</context>
<context>
    <name>finlab::ui::ExportDialog</name>
    <message>
        <location filename="../ui/export_dialog.cpp" line="17"/>
        <source>Export plot image</source>
        <translation>Export plot image</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="17"/>
        <source>Export plot data</source>
        <translation>Export plot data</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="20"/>
        <source>File to write: .png, .svg or .pdf</source>
        <translation>File to write: .png, .svg or .pdf</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="20"/>
        <source>CSV file to write</source>
        <translation>CSV file to write</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="21"/>
        <source>Browse…</source>
        <translation>Browse…</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="22"/>
        <source>Choose the file</source>
        <translation>Choose the file</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="24"/>
        <source>Images (*.png *.svg *.pdf)</source>
        <translation>Images (*.png *.svg *.pdf)</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="24"/>
        <source>CSV files (*.csv)</source>
        <translation>CSV files (*.csv)</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="33"/>
        <source>File:</source>
        <translation>File:</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="39"/>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="43"/>
        <source>Width of the image (points for PDF)</source>
        <translation>Width of the image (points for PDF)</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="44"/>
        <source>Height of the image (points for PDF)</source>
        <translation>Height of the image (points for PDF)</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="45"/>
        <source>Width:</source>
        <translation>Width:</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="46"/>
        <source>Height:</source>
        <translation>Height:</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="48"/>
        <source>Visible range</source>
        <translation>Visible range</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="49"/>
        <source>Whole history</source>
        <translation>Whole history</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="51"/>
        <source>Only the rows inside the plot&apos;s time axis</source>
        <translation>Only the rows inside the plot&apos;s time axis</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="52"/>
        <source>Every row the plot holds</source>
        <translation>Every row the plot holds</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="53"/>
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
        <location filename="../ui/main_window.cpp" line="89"/>
        <source>Rig error, tail centred: %1</source>
        <translation>Rig error, tail centred: %1</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="92"/>
        <source>Rig outage, tail stopped: %1. Waiting up to two minutes for it to return.</source>
        <translation>Rig outage, tail stopped: %1. Waiting up to two minutes for it to return.</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="93"/>
        <source>The rig is back; samples flow again. The tail stays centred until you start it.</source>
        <translation>The rig is back; samples flow again. The tail stays centred until you start it.</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="241"/>
        <source>Apply</source>
        <translation>Apply</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="243"/>
        <source>Stop recording</source>
        <translation>Stop recording</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="249"/>
        <source>Stopped: tail centred</source>
        <translation>Stopped: tail centred</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="259"/>
        <source>%1: cannot create the folder</source>
        <translation>%1: cannot create the folder</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="294"/>
        <location filename="../ui/main_window.cpp" line="307"/>
        <source>Saved %1</source>
        <translation>Saved %1</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="296"/>
        <location filename="../ui/main_window.cpp" line="309"/>
        <source>Export</source>
        <translation>Export</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="347"/>
        <location filename="../ui/main_window.cpp" line="446"/>
        <source>About FinLab</source>
        <translation>About FinLab</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="348"/>
        <source>&lt;h3&gt;FinLab&lt;/h3&gt;&lt;p&gt;Identifying and controlling the thrust of a fish-inspired robot&apos;s flapping tail on a force-sensor rig.&lt;/p&gt;&lt;p&gt;%1&lt;/p&gt;</source>
        <translation>&lt;h3&gt;FinLab&lt;/h3&gt;&lt;p&gt;Identifying and controlling the thrust of a fish-inspired robot&apos;s flapping tail on a force-sensor rig.&lt;/p&gt;&lt;p&gt;%1&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="393"/>
        <source>Close FinLab?</source>
        <translation>Close FinLab?</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="394"/>
        <source>Rig runs of the tuning panel that could not be saved: %1. Closing loses them. Close anyway?</source>
        <translation>Rig runs of the tuning panel that could not be saved: %1. Closing loses them. Close anyway?</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="423"/>
        <source>FinLab — %1</source>
        <translation>FinLab — %1</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="423"/>
        <source>FinLab</source>
        <translation>FinLab</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="424"/>
        <source>Rig</source>
        <translation>Rig</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="424"/>
        <source>Tail</source>
        <translation>Tail</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="424"/>
        <source>Recording</source>
        <translation>Recording</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="424"/>
        <source>Force vector</source>
        <translation>Force vector</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="424"/>
        <source>Statistics</source>
        <translation>Statistics</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="427"/>
        <source>&amp;File</source>
        <translation>&amp;File</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="427"/>
        <source>&amp;Rig</source>
        <translation>&amp;Rig</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="427"/>
        <source>&amp;Tail</source>
        <translation>&amp;Tail</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="427"/>
        <source>&amp;View</source>
        <translation>&amp;View</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="427"/>
        <source>&amp;Help</source>
        <translation>&amp;Help</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="427"/>
        <source>&amp;Language</source>
        <translation>&amp;Language</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="435"/>
        <source>STOP</source>
        <translation>STOP</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="435"/>
        <source>Stop flapping and centre the tail (Esc)</source>
        <translation>Stop flapping and centre the tail (Esc)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="238"/>
        <source>Disconnect</source>
        <translation>Disconnect</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="238"/>
        <source>Connect</source>
        <translation>Connect</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="436"/>
        <source>Connect to the rig chosen in the Rig panel, or disconnect (Ctrl+K)</source>
        <translation>Connect to the rig chosen in the Rig panel, or disconnect (Ctrl+K)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="437"/>
        <source>Tare</source>
        <translation>Tare</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="437"/>
        <source>Zero the sensor with the tail held still (Ctrl+T)</source>
        <translation>Zero the sensor with the tail held still (Ctrl+T)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="241"/>
        <source>Start flapping</source>
        <translation>Start flapping</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="438"/>
        <source>Send a, b, f from the Tail panel (F5)</source>
        <translation>Send a, b, f from the Tail panel (F5)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="243"/>
        <source>Record</source>
        <translation>Record</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="439"/>
        <source>Start or stop recording into a session folder (Ctrl+R)</source>
        <translation>Start or stop recording into a session folder (Ctrl+R)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="440"/>
        <source>Open recording…</source>
        <translation>Open recording…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="440"/>
        <source>Open a recorded CSV and replay it (Ctrl+O)</source>
        <translation>Open a recorded CSV and replay it (Ctrl+O)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="441"/>
        <source>Export plot image…</source>
        <translation>Export plot image…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="441"/>
        <source>Save the active plot as PNG, SVG or PDF (Ctrl+E)</source>
        <translation>Save the active plot as PNG, SVG or PDF (Ctrl+E)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="442"/>
        <source>Export plot data…</source>
        <translation>Export plot data…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="442"/>
        <source>Save the data of the active plot as CSV (Ctrl+Shift+E)</source>
        <translation>Save the data of the active plot as CSV (Ctrl+Shift+E)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="443"/>
        <source>Pause plots</source>
        <translation>Pause plots</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="443"/>
        <source>Freeze or resume the plots (Space)</source>
        <translation>Freeze or resume the plots (Space)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="444"/>
        <source>Follow latest</source>
        <translation>Follow latest</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="444"/>
        <source>Undo zoom and pan (Home)</source>
        <translation>Undo zoom and pan (Home)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="445"/>
        <source>Quit</source>
        <translation>Quit</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="445"/>
        <source>Centre the tail, close the rig and quit (Ctrl+Q)</source>
        <translation>Centre the tail, close the rig and quit (Ctrl+Q)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="446"/>
        <source>Versions of FinLab and its libraries (F1)</source>
        <translation>Versions of FinLab and its libraries (F1)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="447"/>
        <source>Sessions…</source>
        <translation>Sessions…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="447"/>
        <source>Past sessions: open, report, compare fins (Ctrl+Shift+O)</source>
        <translation>Past sessions: open, report, compare fins (Ctrl+Shift+O)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="448"/>
        <source>System language</source>
        <translation>System language</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="448"/>
        <source>Follow the system&apos;s language</source>
        <translation>Follow the system&apos;s language</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="451"/>
        <source>Stop</source>
        <translation>Stop</translation>
    </message>
    <message>
        <location filename="../ui/main_window_analysis.cpp" line="64"/>
        <source>&amp;Analysis</source>
        <translation>&amp;Analysis</translation>
    </message>
    <message>
        <location filename="../ui/main_window_analysis.cpp" line="65"/>
        <source>Models…</source>
        <translation>Models…</translation>
    </message>
    <message>
        <location filename="../ui/main_window_analysis.cpp" line="66"/>
        <source>Fitted static and FOPDT models of a session folder</source>
        <translation>Fitted static and FOPDT models of a session folder</translation>
    </message>
    <message>
        <location filename="../ui/main_window_analysis.cpp" line="67"/>
        <source>Controller tuning…</source>
        <translation>Controller tuning…</translation>
    </message>
    <message>
        <location filename="../ui/main_window_analysis.cpp" line="68"/>
        <source>Tune a controller on a FOPDT model and run it on the rig</source>
        <translation>Tune a controller on a FOPDT model and run it on the rig</translation>
    </message>
    <message>
        <location filename="../ui/main_window_analysis.cpp" line="69"/>
        <source>FinLab — Models</source>
        <translation>FinLab — Models</translation>
    </message>
    <message>
        <location filename="../ui/main_window_analysis.cpp" line="70"/>
        <source>FinLab — Controller tuning</source>
        <translation>FinLab — Controller tuning</translation>
    </message>
</context>
<context>
    <name>finlab::ui::ModelView</name>
    <message>
        <location filename="../ui/models/model_view.cpp" line="57"/>
        <source>%1: not a folder</source>
        <translation>%1: not a folder</translation>
    </message>
    <message>
        <location filename="../ui/models/model_view.cpp" line="98"/>
        <source>Open a session folder</source>
        <translation>Open a session folder</translation>
    </message>
    <message>
        <location filename="../ui/models/model_view.cpp" line="115"/>
        <source>Open session…</source>
        <translation>Open session…</translation>
    </message>
    <message>
        <location filename="../ui/models/model_view.cpp" line="117"/>
        <source>No session: open a folder written by finlab sweep, modulate or step</source>
        <translation>No session: open a folder written by finlab sweep, modulate or step</translation>
    </message>
    <message>
        <location filename="../ui/models/model_view.cpp" line="118"/>
        <source>Target</source>
        <translation>Target</translation>
    </message>
    <message>
        <location filename="../ui/models/model_view.cpp" line="119"/>
        <source>forward force</source>
        <translation>forward force</translation>
    </message>
    <message>
        <location filename="../ui/models/model_view.cpp" line="120"/>
        <source>lateral force</source>
        <translation>lateral force</translation>
    </message>
    <message>
        <location filename="../ui/models/model_view.cpp" line="121"/>
        <source>Static model (baskets)</source>
        <translation>Static model (baskets)</translation>
    </message>
    <message>
        <location filename="../ui/models/model_view.cpp" line="122"/>
        <source>Step response (FOPDT)</source>
        <translation>Step response (FOPDT)</translation>
    </message>
    <message>
        <location filename="../ui/models/model_view.cpp" line="123"/>
        <source>Choose a session folder: a sweep (results.csv) or a step test or modulated run (samples.csv)</source>
        <translation>Choose a session folder: a sweep (results.csv) or a step test or modulated run (samples.csv)</translation>
    </message>
    <message>
        <location filename="../ui/models/model_view.cpp" line="124"/>
        <source>The force the models describe: forward (thrust) or lateral (side) force</source>
        <translation>The force the models describe: forward (thrust) or lateral (side) force</translation>
    </message>
    <message>
        <location filename="../ui/models/model_view.cpp" line="126"/>
        <source>Show more tabs</source>
        <translation>Show more tabs</translation>
    </message>
</context>
<context>
    <name>finlab::ui::PlotView</name>
    <message>
        <location filename="../ui/plot/plot_view.cpp" line="356"/>
        <source>%1: the plot has no data</source>
        <translation>%1: the plot has no data</translation>
    </message>
</context>
<context>
    <name>finlab::ui::PlotsPanel</name>
    <message>
        <location filename="../ui/plots_panel.cpp" line="170"/>
        <source>Time window:</source>
        <translation>Time window:</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="171"/>
        <source>5 s</source>
        <translation>5 s</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="171"/>
        <source>10 s</source>
        <translation>10 s</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="171"/>
        <source>30 s</source>
        <translation>30 s</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="171"/>
        <source>1 min</source>
        <translation>1 min</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="171"/>
        <source>5 min</source>
        <translation>5 min</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="171"/>
        <source>30 min</source>
        <translation>30 min</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="171"/>
        <source>Whole history</source>
        <translation>Whole history</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="174"/>
        <source>How much of the latest data the plots show</source>
        <translation>How much of the latest data the plots show</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="175"/>
        <source>Pause</source>
        <translation>Pause</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="176"/>
        <source>Freeze the plots to read them; acquisition and recording go on (Space)</source>
        <translation>Freeze the plots to read them; acquisition and recording go on (Space)</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="177"/>
        <source>Follow</source>
        <translation>Follow</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="178"/>
        <source>Undo zoom and pan and follow the latest data again (Home)</source>
        <translation>Undo zoom and pan and follow the latest data again (Home)</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="179"/>
        <source>Export image…</source>
        <translation>Export image…</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="180"/>
        <source>Save the active plot as PNG, SVG or PDF at a chosen size</source>
        <translation>Save the active plot as PNG, SVG or PDF at a chosen size</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="181"/>
        <source>Export data…</source>
        <translation>Export data…</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="182"/>
        <source>Save the data behind the active plot (visible range or all) as CSV</source>
        <translation>Save the data behind the active plot (visible range or all) as CSV</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="183"/>
        <source>wheel: zoom · drag: pan · click / shift+click: cursors</source>
        <translation>wheel: zoom · drag: pan · click / shift+click: cursors</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="185"/>
        <source>t (s)</source>
        <translation>t (s)</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="187"/>
        <location filename="../ui/plots_panel.cpp" line="191"/>
        <source>force (N)</source>
        <translation>force (N)</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="189"/>
        <source>torque (N·m)</source>
        <translation>torque (N·m)</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="193"/>
        <source>θ (deg)</source>
        <translation>θ (deg)</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="196"/>
        <source>Cycle-mean force (N), 0° = forward</source>
        <translation>Cycle-mean force (N), 0° = forward</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="186"/>
        <source>Raw forces</source>
        <translation>Raw forces</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="188"/>
        <source>Raw torques</source>
        <translation>Raw torques</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="190"/>
        <source>Forward and lateral force</source>
        <translation>Forward and lateral force</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="192"/>
        <source>Commanded tail angle</source>
        <translation>Commanded tail angle</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="194"/>
        <source>forward</source>
        <translation>forward</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="194"/>
        <source>lateral</source>
        <translation>lateral</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="194"/>
        <source>forward (cycle)</source>
        <translation>forward (cycle)</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="194"/>
        <source>lateral (cycle)</source>
        <translation>lateral (cycle)</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="195"/>
        <source>θ commanded</source>
        <translation>θ commanded</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="197"/>
        <source>latest cycle</source>
        <translation>latest cycle</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="197"/>
        <source>cycle means in the window</source>
        <translation>cycle means in the window</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="199"/>
        <source>Click to make this the active plot (statistics, export)</source>
        <translation>Click to make this the active plot (statistics, export)</translation>
    </message>
</context>
<context>
    <name>finlab::ui::PolarView</name>
    <message>
        <location filename="../ui/plot/polar_view.cpp" line="140"/>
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
        <location filename="../ui/wizards/profile_params_page.cpp" line="81"/>
        <source>Frequency f:</source>
        <translation>Frequency f:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="56"/>
        <source>Smallest amplitude:</source>
        <translation>Smallest amplitude:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="56"/>
        <source>Amplitude swing:</source>
        <translation>Amplitude swing:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="57"/>
        <source>Amplitude modulation:</source>
        <translation>Amplitude modulation:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="57"/>
        <source>Offset amplitude:</source>
        <translation>Offset amplitude:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="57"/>
        <source>Offset modulation:</source>
        <translation>Offset modulation:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="58"/>
        <source>Duration:</source>
        <translation>Duration:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="79"/>
        <source>Kind:</source>
        <translation>Kind:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="80"/>
        <source>Before the step:</source>
        <translation>Before the step:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="80"/>
        <source>After the step:</source>
        <translation>After the step:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="80"/>
        <source>Amplitude a:</source>
        <translation>Amplitude a:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="81"/>
        <source>Offset b:</source>
        <translation>Offset b:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="81"/>
        <source>Seconds before:</source>
        <translation>Seconds before:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="82"/>
        <source>Seconds after:</source>
        <translation>Seconds after:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="86"/>
        <source>Repeats:</source>
        <translation>Repeats:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="101"/>
        <source>Tare first:</source>
        <translation>Tare first:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="108"/>
        <source>Folder:</source>
        <translation>Folder:</translation>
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
        <location filename="../ui/wizards/profile_params_page.cpp" line="103"/>
        <source>Browse…</source>
        <translation>Browse…</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="116"/>
        <source>Run</source>
        <translation>Run</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="126"/>
        <source>On the command line: finlab %1 --%2</source>
        <translation>On the command line: finlab %1 --%2</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="154"/>
        <source>Output folder</source>
        <translation>Output folder</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="168"/>
        <source>No rig is connected: connect one in the Rig panel first.</source>
        <translation>No rig is connected: connect one in the Rig panel first.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="170"/>
        <source>Another experiment is running: wait for it to end or abort it first.</source>
        <translation>Another experiment is running: wait for it to end or abort it first.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="201"/>
        <source>Refused: %1</source>
        <translation>Refused: %1</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="204"/>
        <source>Folder: give the output folder.</source>
        <translation>Folder: give the output folder.</translation>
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
        <source>Step</source>
        <translation>Step</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_result_page.cpp" line="89"/>
        <source>At t (s)</source>
        <translation>At t (s)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_result_page.cpp" line="89"/>
        <source>Magnitude before (N)</source>
        <translation>Magnitude before (N)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_result_page.cpp" line="89"/>
        <source>Magnitude after (N)</source>
        <translation>Magnitude after (N)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_result_page.cpp" line="90"/>
        <source>Angle before (deg)</source>
        <translation>Angle before (deg)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_result_page.cpp" line="90"/>
        <source>Angle after (deg)</source>
        <translation>Angle after (deg)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_result_page.cpp" line="104"/>
        <source>Cycle-averaged forward force against a: r = %1.</source>
        <translation>Cycle-averaged forward force against a: r = %1.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_result_page.cpp" line="106"/>
        <source>Lateral force against b: r = %1.</source>
        <translation>Lateral force against b: r = %1.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_result_page.cpp" line="107"/>
        <source>Fit the static models with: finlab fit --in %1/samples.csv</source>
        <translation>Fit the static models with: finlab fit --in %1/samples.csv</translation>
    </message>
</context>
<context>
    <name>finlab::ui::ProfileRunPage</name>
    <message>
        <location filename="../ui/wizards/profile_run_page.cpp" line="24"/>
        <source>Run</source>
        <translation>Run</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_run_page.cpp" line="28"/>
        <source>%p %</source>
        <translation>%p %</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_run_page.cpp" line="29"/>
        <source>Abort</source>
        <translation>Abort</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_run_page.cpp" line="32"/>
        <source>Cycle-averaged force</source>
        <translation>Cycle-averaged force</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_run_page.cpp" line="34"/>
        <source>forward (N)</source>
        <translation>forward (N)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_run_page.cpp" line="35"/>
        <source>lateral (N)</source>
        <translation>lateral (N)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_run_page.cpp" line="36"/>
        <source>t (s)</source>
        <translation>t (s)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_run_page.cpp" line="36"/>
        <source>N</source>
        <translation>N</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_run_page.cpp" line="91"/>
        <source>Cannot start: %1</source>
        <translation>Cannot start: %1</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_run_page.cpp" line="104"/>
        <source>Taring, then %1 s of %2 into %3.</source>
        <translation>Taring, then %1 s of %2 into %3.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_run_page.cpp" line="106"/>
        <source>step test</source>
        <translation>step test</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_run_page.cpp" line="106"/>
        <source>modulated sweep</source>
        <translation>modulated sweep</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_run_page.cpp" line="162"/>
        <source>The run failed: %1. The tail is centred.</source>
        <translation>The run failed: %1. The tail is centred.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_run_page.cpp" line="164"/>
        <source>Aborted during the tare; nothing was recorded. The tail is centred.</source>
        <translation>Aborted during the tare; nothing was recorded. The tail is centred.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_run_page.cpp" line="166"/>
        <source>Aborted; the tail is centred and the %1 samples so far are in %2.</source>
        <translation>Aborted; the tail is centred and the %1 samples so far are in %2.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_run_page.cpp" line="174"/>
        <source>Recorded %1 samples to %2.</source>
        <translation>Recorded %1 samples to %2.</translation>
    </message>
</context>
<context>
    <name>finlab::ui::ProfileWizard</name>
    <message>
        <location filename="../ui/wizards/profile_wizard.cpp" line="13"/>
        <source>Step test</source>
        <translation>Step test</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_wizard.cpp" line="13"/>
        <source>Modulated sweep</source>
        <translation>Modulated sweep</translation>
    </message>
</context>
<context>
    <name>finlab::ui::RecordingPanel</name>
    <message>
        <location filename="../ui/recording_panel.cpp" line="59"/>
        <source>Folder for recording sessions</source>
        <translation>Folder for recording sessions</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="70"/>
        <location filename="../ui/recording_panel.cpp" line="126"/>
        <source>Open a recording</source>
        <translation>Open a recording</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="71"/>
        <source>CSV files (*.csv);;All files (*)</source>
        <translation>CSV files (*.csv);;All files (*)</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="98"/>
        <source>Cannot record: %1</source>
        <translation>Cannot record: %1</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="101"/>
        <source>Recording into %1</source>
        <translation>Recording into %1</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="111"/>
        <source>Recording stopped with an error: %1</source>
        <translation>Recording stopped with an error: %1</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="114"/>
        <source>Recorded %1 samples to %2</source>
        <translation>Recorded %1 samples to %2</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="123"/>
        <source>The recording in progress is stopped, with every sample kept; the tail is centred and the rig disconnected.</source>
        <translation>The recording in progress is stopped, with every sample kept; the tail is centred and the rig disconnected.</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="125"/>
        <source>The tail is centred and the rig disconnected.</source>
        <translation>The tail is centred and the rig disconnected.</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="127"/>
        <source>Replaying %1 leaves the live rig. %2</source>
        <translation>Replaying %1 leaves the live rig. %2</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="136"/>
        <source>Cannot open: %1</source>
        <translation>Cannot open: %1</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="139"/>
        <source>Replaying %1 (%2 samples)</source>
        <translation>Replaying %1 (%2 samples)</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="147"/>
        <source>Stop recording</source>
        <translation>Stop recording</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="147"/>
        <source>Record</source>
        <translation>Record</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="153"/>
        <source>Recording: %1 samples in %2</source>
        <translation>Recording: %1 samples in %2</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="155"/>
        <source>Replay of %1</source>
        <translation>Replay of %1</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="157"/>
        <source>Not recording</source>
        <translation>Not recording</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="169"/>
        <source>Sessions folder:</source>
        <translation>Sessions folder:</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="170"/>
        <source>Each recording gets its own folder in here, named after its start time</source>
        <translation>Each recording gets its own folder in here, named after its start time</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="171"/>
        <source>Browse…</source>
        <translation>Browse…</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="172"/>
        <source>Choose the folder for recording sessions</source>
        <translation>Choose the folder for recording sessions</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="173"/>
        <source>Notes:</source>
        <translation>Notes:</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="174"/>
        <source>Free text saved as notes.txt next to the samples (editable while recording)</source>
        <translation>Free text saved as notes.txt next to the samples (editable while recording)</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="175"/>
        <source>Open recording…</source>
        <translation>Open recording…</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="176"/>
        <source>Open a recorded samples CSV and replay it through the plots (Ctrl+O)</source>
        <translation>Open a recorded samples CSV and replay it through the plots (Ctrl+O)</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="177"/>
        <source>Start or stop recording every sample into a new session folder (Ctrl+R)</source>
        <translation>Start or stop recording every sample into a new session folder (Ctrl+R)</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="178"/>
        <source>What is being recorded or replayed</source>
        <translation>What is being recorded or replayed</translation>
    </message>
</context>
<context>
    <name>finlab::ui::RigPanel</name>
    <message>
        <location filename="../ui/rig_panel.cpp" line="118"/>
        <source>Taring: the tail is held still for 2 s</source>
        <translation>Taring: the tail is held still for 2 s</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="122"/>
        <source>Tare done</source>
        <translation>Tare done</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="122"/>
        <source>Tare failed: %1</source>
        <translation>Tare failed: %1</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="172"/>
        <source>Choose the FT300&apos;s serial port first</source>
        <translation>Choose the FT300&apos;s serial port first</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="177"/>
        <source>Cannot connect: %1</source>
        <translation>Cannot connect: %1</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="180"/>
        <source>Connected: %1</source>
        <translation>Connected: %1</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="195"/>
        <location filename="../ui/rig_panel.cpp" line="270"/>
        <source>(none)</source>
        <translation>(none)</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="204"/>
        <source>Not connected</source>
        <translation>Not connected</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="208"/>
        <source>Stream: %1 frames, %2 frames/s, %3 CRC errors, %4 resyncs, %5 gaps, %6 stalls</source>
        <translation>Stream: %1 frames, %2 frames/s, %3 CRC errors, %4 resyncs, %5 gaps, %6 stalls</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="231"/>
        <source>Disconnect</source>
        <translation>Disconnect</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="231"/>
        <source>Connect</source>
        <translation>Connect</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="253"/>
        <source>Rig:</source>
        <translation>Rig:</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="254"/>
        <source>Simulated tank</source>
        <translation>Simulated tank</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="255"/>
        <source>Hardware (FT300, servo, UR5)</source>
        <translation>Hardware (FT300, servo, UR5)</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="256"/>
        <source>The simulated tank rig, or the hardware on serial ports and the network</source>
        <translation>The simulated tank rig, or the hardware on serial ports and the network</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="257"/>
        <source>Simulator</source>
        <translation>Simulator</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="258"/>
        <source>Fin:</source>
        <translation>Fin:</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="259"/>
        <source>The fin design the simulated tank reproduces (the paper&apos;s fin table)</source>
        <translation>The fin design the simulated tank reproduces (the paper&apos;s fin table)</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="260"/>
        <source>Seed:</source>
        <translation>Seed:</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="261"/>
        <source>Seed of the simulated sensor noise: the same seed gives the same run</source>
        <translation>Seed of the simulated sensor noise: the same seed gives the same run</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="262"/>
        <source>Speed:</source>
        <translation>Speed:</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="263"/>
        <source>How much faster than real time the simulated rig runs</source>
        <translation>How much faster than real time the simulated rig runs</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="264"/>
        <source>Hardware</source>
        <translation>Hardware</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="265"/>
        <source>FT300 port:</source>
        <translation>FT300 port:</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="266"/>
        <source>Serial port of the Robotiq FT300 force-torque sensor</source>
        <translation>Serial port of the Robotiq FT300 force-torque sensor</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="267"/>
        <source>Servo port:</source>
        <translation>Servo port:</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="268"/>
        <source>Serial port of the Arduino driving the tail servo (none: sensor only)</source>
        <translation>Serial port of the Arduino driving the tail servo (none: sensor only)</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="271"/>
        <source>UR5 host:</source>
        <translation>UR5 host:</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="272"/>
        <source>none</source>
        <translation>none</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="273"/>
        <source>Host name or address of the UR5 arm that tows the rig (empty: no tow)</source>
        <translation>Host name or address of the UR5 arm that tows the rig (empty: no tow)</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="274"/>
        <source>Open the rig and start acquiring, or centre the tail and close it</source>
        <translation>Open the rig and start acquiring, or centre the tail and close it</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="275"/>
        <source>Tare</source>
        <translation>Tare</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="276"/>
        <source>Hold the tail still for 2 s and take the mean as the sensor&apos;s zero</source>
        <translation>Hold the tail still for 2 s and take the mean as the sensor&apos;s zero</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="240"/>
        <source>What the rig reports about itself; written into every recording</source>
        <translation>What the rig reports about itself; written into every recording</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="277"/>
        <source>Frames received, rate, frames rejected by their CRC, bytes skipped to find a frame, 10 ms slots with no frame, and pauses the stream recovered from</source>
        <translation>Frames received, rate, frames rejected by their CRC, bytes skipped to find a frame, 10 ms slots with no frame, and pauses the stream recovered from</translation>
    </message>
</context>
<context>
    <name>finlab::ui::RigRunBox</name>
    <message>
        <location filename="../ui/tuning/rig_run_box.cpp" line="72"/>
        <source>A run is already going</source>
        <translation>A run is already going</translation>
    </message>
    <message>
        <location filename="../ui/tuning/rig_run_box.cpp" line="76"/>
        <source>Connect a rig first (Rig &gt; Connect)</source>
        <translation>Connect a rig first (Rig &gt; Connect)</translation>
    </message>
    <message>
        <location filename="../ui/tuning/rig_run_box.cpp" line="100"/>
        <source>The %1</source>
        <translation>The %1</translation>
    </message>
    <message>
        <location filename="../ui/tuning/rig_run_box.cpp" line="123"/>
        <source>Running %1 on %2 for %3 s…</source>
        <translation>Running %1 on %2 for %3 s…</translation>
    </message>
    <message>
        <location filename="../ui/tuning/rig_run_box.cpp" line="138"/>
        <source>%1: RMSE %2 N, max |error| after the first cycle %3 N</source>
        <translation>%1: RMSE %2 N, max |error| after the first cycle %3 N</translation>
    </message>
    <message>
        <location filename="../ui/tuning/rig_run_box.cpp" line="141"/>
        <source>%1 ended early: %2; the tail is centred</source>
        <translation>%1 ended early: %2; the tail is centred</translation>
    </message>
    <message>
        <location filename="../ui/tuning/rig_run_box.cpp" line="155"/>
        <source>Run on the rig</source>
        <translation>Run on the rig</translation>
    </message>
    <message>
        <location filename="../ui/tuning/rig_run_box.cpp" line="156"/>
        <source>Reference</source>
        <translation>Reference</translation>
    </message>
    <message>
        <location filename="../ui/tuning/rig_run_box.cpp" line="157"/>
        <source>half-sine:min=N,max=N,period=S | step:to=N[,from=N,at=S] | ramp:from=N,to=N,duration=S[,at=S] | csv:FILE</source>
        <translation>half-sine:min=N,max=N,period=S | step:to=N[,from=N,at=S] | ramp:from=N,to=N,duration=S[,at=S] | csv:FILE</translation>
    </message>
    <message>
        <location filename="../ui/tuning/rig_run_box.cpp" line="158"/>
        <source>Duration</source>
        <translation>Duration</translation>
    </message>
    <message>
        <location filename="../ui/tuning/rig_run_box.cpp" line="159"/>
        <source>Offset b</source>
        <translation>Offset b</translation>
    </message>
    <message>
        <location filename="../ui/tuning/rig_run_box.cpp" line="160"/>
        <source>Frequency f</source>
        <translation>Frequency f</translation>
    </message>
    <message>
        <location filename="../ui/tuning/rig_run_box.cpp" line="161"/>
        <source>Run on rig</source>
        <translation>Run on rig</translation>
    </message>
    <message>
        <location filename="../ui/tuning/rig_run_box.cpp" line="162"/>
        <source>Stop</source>
        <translation>Stop</translation>
    </message>
    <message>
        <location filename="../ui/tuning/rig_run_box.cpp" line="163"/>
        <source>Tracking time on the rig</source>
        <translation>Tracking time on the rig</translation>
    </message>
    <message>
        <location filename="../ui/tuning/rig_run_box.cpp" line="164"/>
        <source>Tail offset held during the run</source>
        <translation>Tail offset held during the run</translation>
    </message>
    <message>
        <location filename="../ui/tuning/rig_run_box.cpp" line="165"/>
        <source>Flapping frequency held during the run</source>
        <translation>Flapping frequency held during the run</translation>
    </message>
    <message>
        <location filename="../ui/tuning/rig_run_box.cpp" line="166"/>
        <source>Track the reference on the connected rig with the controller shown, as finlab track</source>
        <translation>Track the reference on the connected rig with the controller shown, as finlab track</translation>
    </message>
    <message>
        <location filename="../ui/tuning/rig_run_box.cpp" line="167"/>
        <source>Abort the run; the tail is centred</source>
        <translation>Abort the run; the tail is centred</translation>
    </message>
</context>
<context>
    <name>finlab::ui::RunComparison</name>
    <message>
        <location filename="../ui/tuning/run_comparison.cpp" line="95"/>
        <source>%1 saved in %2</source>
        <translation>%1 saved in %2</translation>
    </message>
    <message>
        <location filename="../ui/tuning/run_comparison.cpp" line="97"/>
        <source>%1 is not saved: %2. Use Save run… to write it elsewhere.</source>
        <translation>%1 is not saved: %2. Use Save run… to write it elsewhere.</translation>
    </message>
    <message>
        <location filename="../ui/tuning/run_comparison.cpp" line="153"/>
        <source>%1 (stopped)</source>
        <translation>%1 (stopped)</translation>
    </message>
    <message>
        <location filename="../ui/tuning/run_comparison.cpp" line="154"/>
        <source>Not saved</source>
        <translation>Not saved</translation>
    </message>
    <message>
        <location filename="../ui/tuning/run_comparison.cpp" line="155"/>
        <source>Saved in %1</source>
        <translation>Saved in %1</translation>
    </message>
    <message>
        <location filename="../ui/tuning/run_comparison.cpp" line="158"/>
        <source>On the command line: finlab track --controller %1</source>
        <translation>On the command line: finlab track --controller %1</translation>
    </message>
    <message>
        <location filename="../ui/tuning/run_comparison.cpp" line="185"/>
        <source>reference (%1)</source>
        <translation>reference (%1)</translation>
    </message>
    <message>
        <location filename="../ui/tuning/run_comparison.cpp" line="189"/>
        <source>t (s)</source>
        <translation>t (s)</translation>
    </message>
    <message>
        <location filename="../ui/tuning/run_comparison.cpp" line="189"/>
        <source>forward cycle mean (N)</source>
        <translation>forward cycle mean (N)</translation>
    </message>
    <message>
        <location filename="../ui/tuning/run_comparison.cpp" line="213"/>
        <source>There is no run %1</source>
        <translation>There is no run %1</translation>
    </message>
    <message>
        <location filename="../ui/tuning/run_comparison.cpp" line="233"/>
        <source>Save %1 into a folder</source>
        <translation>Save %1 into a folder</translation>
    </message>
    <message>
        <location filename="../ui/tuning/run_comparison.cpp" line="253"/>
        <source>%1 holds another session (%2); choose another folder.</source>
        <translation>%1 holds another session (%2); choose another folder.</translation>
    </message>
    <message>
        <location filename="../ui/tuning/run_comparison.cpp" line="257"/>
        <source>Replace the run?</source>
        <translation>Replace the run?</translation>
    </message>
    <message>
        <location filename="../ui/tuning/run_comparison.cpp" line="258"/>
        <source>%1 already holds a tracking run. Replace its track.csv and metrics.json?</source>
        <translation>%1 already holds a tracking run. Replace its track.csv and metrics.json?</translation>
    </message>
    <message>
        <location filename="../ui/tuning/run_comparison.cpp" line="264"/>
        <source>Saved %1 to %2</source>
        <translation>Saved %1 to %2</translation>
    </message>
    <message>
        <location filename="../ui/tuning/run_comparison.cpp" line="286"/>
        <source>Run</source>
        <translation>Run</translation>
    </message>
    <message>
        <location filename="../ui/tuning/run_comparison.cpp" line="286"/>
        <source>Controller</source>
        <translation>Controller</translation>
    </message>
    <message>
        <location filename="../ui/tuning/run_comparison.cpp" line="286"/>
        <source>Reference</source>
        <translation>Reference</translation>
    </message>
    <message>
        <location filename="../ui/tuning/run_comparison.cpp" line="287"/>
        <source>Max |e| after 1st cycle (N)</source>
        <translation>Max |e| after 1st cycle (N)</translation>
    </message>
    <message>
        <location filename="../ui/tuning/run_comparison.cpp" line="288"/>
        <source>RMSE after 1st cycle (N)</source>
        <translation>RMSE after 1st cycle (N)</translation>
    </message>
    <message>
        <location filename="../ui/tuning/run_comparison.cpp" line="288"/>
        <source>Saturated (s)</source>
        <translation>Saturated (s)</translation>
    </message>
    <message>
        <location filename="../ui/tuning/run_comparison.cpp" line="286"/>
        <source>Kp</source>
        <translation>Kp</translation>
    </message>
    <message>
        <location filename="../ui/tuning/run_comparison.cpp" line="286"/>
        <source>Ki</source>
        <translation>Ki</translation>
    </message>
    <message>
        <location filename="../ui/tuning/run_comparison.cpp" line="286"/>
        <source>Kd</source>
        <translation>Kd</translation>
    </message>
    <message>
        <location filename="../ui/tuning/run_comparison.cpp" line="287"/>
        <source>RMSE (N)</source>
        <translation>RMSE (N)</translation>
    </message>
    <message>
        <location filename="../ui/tuning/run_comparison.cpp" line="287"/>
        <source>IAE (N s)</source>
        <translation>IAE (N s)</translation>
    </message>
    <message>
        <location filename="../ui/tuning/run_comparison.cpp" line="289"/>
        <source>Remove run</source>
        <translation>Remove run</translation>
    </message>
    <message>
        <location filename="../ui/tuning/run_comparison.cpp" line="290"/>
        <source>Remove the selected run from the comparison; its session folder stays</source>
        <translation>Remove the selected run from the comparison; its session folder stays</translation>
    </message>
    <message>
        <location filename="../ui/tuning/run_comparison.cpp" line="291"/>
        <source>Save run…</source>
        <translation>Save run…</translation>
    </message>
    <message>
        <location filename="../ui/tuning/run_comparison.cpp" line="292"/>
        <source>Write the selected run into a folder as finlab track --out does (track.csv, metrics.json); the Sessions browser and finlab report open it</source>
        <translation>Write the selected run into a folder as finlab track --out does (track.csv, metrics.json); the Sessions browser and finlab report open it</translation>
    </message>
    <message>
        <location filename="../ui/tuning/run_comparison.cpp" line="294"/>
        <source>The reference and the measured cycle-mean forward force of every ticked run</source>
        <translation>The reference and the measured cycle-mean forward force of every ticked run</translation>
    </message>
    <message>
        <location filename="../ui/tuning/run_comparison.cpp" line="295"/>
        <source>Runs on the rig: reference and measured force</source>
        <translation>Runs on the rig: reference and measured force</translation>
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
        <location filename="../ui/session_status_bar.cpp" line="44"/>
        <source>Frames lost (10 ms slots with no frame), frames rejected by their CRC, pauses the stream recovered from, and the times the sensor was lost and how long it was away in all</source>
        <translation>Frames lost (10 ms slots with no frame), frames rejected by their CRC, pauses the stream recovered from, and the times the sensor was lost and how long it was away in all</translation>
    </message>
    <message>
        <location filename="../ui/session_status_bar.cpp" line="52"/>
        <source>frames lost %1 · CRC errors %2 · stalls %3</source>
        <translation>frames lost %1 · CRC errors %2 · stalls %3</translation>
    </message>
    <message>
        <location filename="../ui/session_status_bar.cpp" line="54"/>
        <source> · sensor lost %1× for %2 s</source>
        <translation> · sensor lost %1× for %2 s</translation>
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
        <location filename="../ui/session_status_bar.cpp" line="46"/>
        <source>Recording state</source>
        <translation>Recording state</translation>
    </message>
    <message>
        <location filename="../ui/session_status_bar.cpp" line="47"/>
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
        <location filename="../ui/sessions/sessions_window.cpp" line="61"/>
        <location filename="../ui/sessions/sessions_window.cpp" line="79"/>
        <source>Fin comparison</source>
        <translation>Fin comparison</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_window.cpp" line="77"/>
        <source>FinLab — Sessions</source>
        <translation>FinLab — Sessions</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_window.cpp" line="78"/>
        <source>Sessions</source>
        <translation>Sessions</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_window.cpp" line="81"/>
        <source>Show more tabs</source>
        <translation>Show more tabs</translation>
    </message>
</context>
<context>
    <name>finlab::ui::StaticModelPage</name>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="109"/>
        <source>Saved %1</source>
        <translation>Saved %1</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="129"/>
        <source>%1: no results.csv or samples.csv to fit</source>
        <translation>%1: no results.csv or samples.csv to fit</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="177"/>
        <source>Tick at least one basket to fit</source>
        <translation>Tick at least one basket to fit</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="190"/>
        <source>%1 on %2 rows of %3</source>
        <translation>%1 on %2 rows of %3</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="192"/>
        <source> (%1 of %2 skipped: an empty cell)</source>
        <translation> (%1 of %2 skipped: an empty cell)</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="194"/>
        <source>MAE in percent of the target&apos;s range; CV: %1 contiguous folds. Lowest cross-validated MAE: %2; recommended: %3 (the smallest basket within one standard error of the lowest).</source>
        <translation>MAE in percent of the target&apos;s range; CV: %1 contiguous folds. Lowest cross-validated MAE: %2; recommended: %3 (the smallest basket within one standard error of the lowest).</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="213"/>
        <source>★ recommended</source>
        <translation>★ recommended</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="213"/>
        <source>lowest CV MAE</source>
        <translation>lowest CV MAE</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="252"/>
        <source>data</source>
        <translation>data</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="252"/>
        <source>model %1</source>
        <translation>model %1</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="253"/>
        <source>residual</source>
        <translation>residual</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="254"/>
        <source>t (s)</source>
        <translation>t (s)</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="254"/>
        <source>row</source>
        <translation>row</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="256"/>
        <source>residual (N)</source>
        <translation>residual (N)</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="257"/>
        <source>%1: data and model %2</source>
        <translation>%1: data and model %2</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="258"/>
        <source>Residuals of %1</source>
        <translation>Residuals of %1</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="273"/>
        <source>Fit the baskets first</source>
        <translation>Fit the baskets first</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="300"/>
        <source>Data</source>
        <translation>Data</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="301"/>
        <source>Baskets</source>
        <translation>Baskets</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="302"/>
        <source>CV folds</source>
        <translation>CV folds</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="303"/>
        <source>Fit baskets</source>
        <translation>Fit baskets</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="304"/>
        <source>Save model</source>
        <translation>Save model</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="305"/>
        <source>The session&apos;s CSV to fit: results.csv holds one row per held regime, samples.csv every sample</source>
        <translation>The session&apos;s CSV to fit: results.csv holds one row per held regime, samples.csv every sample</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="306"/>
        <source>The paper&apos;s baskets of regressor terms to compare; each adds two terms to the previous one</source>
        <translation>The paper&apos;s baskets of regressor terms to compare; each adds two terms to the previous one</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="307"/>
        <source>Contiguous blocks of rows held out in turn for the cross-validated MAE</source>
        <translation>Contiguous blocks of rows held out in turn for the cross-validated MAE</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="308"/>
        <source>Fit the ticked baskets and compare them, as finlab fit --compare</source>
        <translation>Fit the ticked baskets and compare them, as finlab fit --compare</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="309"/>
        <source>The target column and the selected basket&apos;s model on the same rows</source>
        <translation>The target column and the selected basket&apos;s model on the same rows</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="310"/>
        <source>Data minus model for the selected basket</source>
        <translation>Data minus model for the selected basket</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="311"/>
        <source>Writes the comparison JSON (as finlab fit --compare --json) into the session folder</source>
        <translation>Writes the comparison JSON (as finlab fit --compare --json) into the session folder</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="313"/>
        <source>Scaled</source>
        <translation>Scaled</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="312"/>
        <source>MAE %</source>
        <translation>MAE %</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="312"/>
        <source>CV MAE %</source>
        <translation>CV MAE %</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="312"/>
        <source>±</source>
        <translation>±</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="312"/>
        <source>R²</source>
        <translation>R²</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="312"/>
        <source>AIC</source>
        <translation>AIC</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="312"/>
        <source>Basket</source>
        <translation>Basket</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="312"/>
        <source>Rank</source>
        <translation>Rank</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="313"/>
        <source>cond(X)</source>
        <translation>cond(X)</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="313"/>
        <source>cond(XᵀX)</source>
        <translation>cond(XᵀX)</translation>
    </message>
</context>
<context>
    <name>finlab::ui::StatsPanel</name>
    <message>
        <location filename="../ui/stats_panel.cpp" line="51"/>
        <source>The polar view has no cursors; pick a time plot for statistics</source>
        <translation>The polar view has no cursors; pick a time plot for statistics</translation>
    </message>
    <message>
        <location filename="../ui/stats_panel.cpp" line="74"/>
        <source>Cursor 1: %1 s · cursor 2: %2 s · Δt = %3 s</source>
        <translation>Cursor 1: %1 s · cursor 2: %2 s · Δt = %3 s</translation>
    </message>
    <message>
        <location filename="../ui/stats_panel.cpp" line="76"/>
        <source>Click a plot for cursor 1, shift+click for cursor 2</source>
        <translation>Click a plot for cursor 1, shift+click for cursor 2</translation>
    </message>
    <message>
        <location filename="../ui/stats_panel.cpp" line="90"/>
        <source>Series</source>
        <translation>Series</translation>
    </message>
    <message>
        <location filename="../ui/stats_panel.cpp" line="90"/>
        <source>Mean</source>
        <translation>Mean</translation>
    </message>
    <message>
        <location filename="../ui/stats_panel.cpp" line="90"/>
        <source>SD</source>
        <translation>SD</translation>
    </message>
    <message>
        <location filename="../ui/stats_panel.cpp" line="90"/>
        <source>Min</source>
        <translation>Min</translation>
    </message>
    <message>
        <location filename="../ui/stats_panel.cpp" line="90"/>
        <source>Max</source>
        <translation>Max</translation>
    </message>
    <message>
        <location filename="../ui/stats_panel.cpp" line="90"/>
        <source>Cursor 1</source>
        <translation>Cursor 1</translation>
    </message>
    <message>
        <location filename="../ui/stats_panel.cpp" line="90"/>
        <source>Cursor 2</source>
        <translation>Cursor 2</translation>
    </message>
    <message>
        <location filename="../ui/stats_panel.cpp" line="91"/>
        <source>Δ 2−1</source>
        <translation>Δ 2−1</translation>
    </message>
    <message>
        <location filename="../ui/stats_panel.cpp" line="92"/>
        <source>Statistics of the data visible in the active plot, and the values at the cursors</source>
        <translation>Statistics of the data visible in the active plot, and the values at the cursors</translation>
    </message>
    <message>
        <location filename="../ui/stats_panel.cpp" line="93"/>
        <source>Time between the two cursors</source>
        <translation>Time between the two cursors</translation>
    </message>
    <message>
        <location filename="../ui/stats_panel.cpp" line="94"/>
        <source>The active plot</source>
        <translation>The active plot</translation>
    </message>
</context>
<context>
    <name>finlab::ui::StepModelPage</name>
    <message>
        <location filename="../ui/models/step_model_page.cpp" line="110"/>
        <source>Saved %1</source>
        <translation>Saved %1</translation>
    </message>
    <message>
        <location filename="../ui/models/step_model_page.cpp" line="130"/>
        <source>%1: no samples.csv with a step test</source>
        <translation>%1: no samples.csv with a step test</translation>
    </message>
    <message>
        <location filename="../ui/models/step_model_page.cpp" line="163"/>
        <source> N/deg</source>
        <translation> N/deg</translation>
    </message>
    <message>
        <location filename="../ui/models/step_model_page.cpp" line="164"/>
        <location filename="../ui/models/step_model_page.cpp" line="165"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location filename="../ui/models/step_model_page.cpp" line="166"/>
        <source>Steps: %1, rows: %8; fit %2 %. Two-point start: K %3, τ %4 s, L %5 s. Residuals: RMSE %6, lag-1 autocorrelation %7.</source>
        <translation>Steps: %1, rows: %8; fit %2 %. Two-point start: K %3, τ %4 s, L %5 s. Residuals: RMSE %6, lag-1 autocorrelation %7.</translation>
    </message>
    <message>
        <location filename="../ui/models/step_model_page.cpp" line="175"/>
        <source>The residuals are correlated: the standard errors assume white residuals and are optimistic.</source>
        <translation>The residuals are correlated: the standard errors assume white residuals and are optimistic.</translation>
    </message>
    <message>
        <location filename="../ui/models/step_model_page.cpp" line="180"/>
        <source>measured %1</source>
        <translation>measured %1</translation>
    </message>
    <message>
        <location filename="../ui/models/step_model_page.cpp" line="180"/>
        <source>FOPDT</source>
        <translation>FOPDT</translation>
    </message>
    <message>
        <location filename="../ui/models/step_model_page.cpp" line="182"/>
        <location filename="../ui/models/step_model_page.cpp" line="183"/>
        <source>t (s)</source>
        <translation>t (s)</translation>
    </message>
    <message>
        <location filename="../ui/models/step_model_page.cpp" line="182"/>
        <source>force (N)</source>
        <translation>force (N)</translation>
    </message>
    <message>
        <location filename="../ui/models/step_model_page.cpp" line="183"/>
        <source>input (deg)</source>
        <translation>input (deg)</translation>
    </message>
    <message>
        <location filename="../ui/models/step_model_page.cpp" line="184"/>
        <source>Step response and fitted FOPDT</source>
        <translation>Step response and fitted FOPDT</translation>
    </message>
    <message>
        <location filename="../ui/models/step_model_page.cpp" line="185"/>
        <location filename="../ui/models/step_model_page.cpp" line="227"/>
        <source>Stepped input</source>
        <translation>Stepped input</translation>
    </message>
    <message>
        <location filename="../ui/models/step_model_page.cpp" line="200"/>
        <source>Fit the step response first</source>
        <translation>Fit the step response first</translation>
    </message>
    <message>
        <location filename="../ui/models/step_model_page.cpp" line="228"/>
        <source>K</source>
        <translation>K</translation>
    </message>
    <message>
        <location filename="../ui/models/step_model_page.cpp" line="229"/>
        <source>τ</source>
        <translation>τ</translation>
    </message>
    <message>
        <location filename="../ui/models/step_model_page.cpp" line="230"/>
        <source>L</source>
        <translation>L</translation>
    </message>
    <message>
        <location filename="../ui/models/step_model_page.cpp" line="231"/>
        <source>Fit FOPDT</source>
        <translation>Fit FOPDT</translation>
    </message>
    <message>
        <location filename="../ui/models/step_model_page.cpp" line="232"/>
        <source>Save model</source>
        <translation>Save model</translation>
    </message>
    <message>
        <location filename="../ui/models/step_model_page.cpp" line="233"/>
        <source>Writes the model JSON (as finlab fit-step --json) into the session folder</source>
        <translation>Writes the model JSON (as finlab fit-step --json) into the session folder</translation>
    </message>
    <message>
        <location filename="../ui/models/step_model_page.cpp" line="234"/>
        <source>Tune this model…</source>
        <translation>Tune this model…</translation>
    </message>
    <message>
        <location filename="../ui/models/step_model_page.cpp" line="235"/>
        <source>The stepped column: a_deg for amplitude steps, b_deg for offset steps</source>
        <translation>The stepped column: a_deg for amplitude steps, b_deg for offset steps</translation>
    </message>
    <message>
        <location filename="../ui/models/step_model_page.cpp" line="236"/>
        <source>Fit K, τ and L to the steps, as finlab fit-step</source>
        <translation>Fit K, τ and L to the steps, as finlab fit-step</translation>
    </message>
    <message>
        <location filename="../ui/models/step_model_page.cpp" line="237"/>
        <source>Open the controller tuning panel on this model</source>
        <translation>Open the controller tuning panel on this model</translation>
    </message>
    <message>
        <location filename="../ui/models/step_model_page.cpp" line="238"/>
        <source>The measured cycle-mean force and the fitted FOPDT&apos;s response</source>
        <translation>The measured cycle-mean force and the fitted FOPDT&apos;s response</translation>
    </message>
    <message>
        <location filename="../ui/models/step_model_page.cpp" line="239"/>
        <source>The stepped input</source>
        <translation>The stepped input</translation>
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
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="191"/>
        <source>Resuming the session in %1 (tests done: %2). The plan is the session&apos;s own.</source>
        <translation>Resuming the session in %1 (tests done: %2). The plan is the session&apos;s own.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="217"/>
        <source>The preset %1 does not fit this rig: %2</source>
        <translation>The preset %1 does not fit this rig: %2</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="226"/>
        <source>Session folder</source>
        <translation>Session folder</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="263"/>
        <source>No rig is connected: connect one in the Rig panel first.</source>
        <translation>No rig is connected: connect one in the Rig panel first.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="265"/>
        <source>Another experiment is running: wait for it to end or abort it first.</source>
        <translation>Another experiment is running: wait for it to end or abort it first.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="271"/>
        <source>The plan is refused: %1</source>
        <translation>The plan is refused: %1</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="274"/>
        <source>Folder: give the session folder.</source>
        <translation>Folder: give the session folder.</translation>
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
        <location filename="../ui/wizards/sweep_results_page.cpp" line="113"/>
        <source>Column &quot;%1&quot; of results.csv</source>
        <translation>Column &quot;%1&quot; of results.csv</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="152"/>
        <source>Test</source>
        <translation>Test</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="152"/>
        <source>b (deg)</source>
        <translation>b (deg)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="153"/>
        <source>Forward (N)</source>
        <translation>Forward (N)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="153"/>
        <source>Side (N)</source>
        <translation>Side (N)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="153"/>
        <source>Forward SD (N)</source>
        <translation>Forward SD (N)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="153"/>
        <source>Side SD (N)</source>
        <translation>Side SD (N)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="154"/>
        <source>Magnitude (N)</source>
        <translation>Magnitude (N)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="154"/>
        <source>Angle (deg)</source>
        <translation>Angle (deg)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="154"/>
        <source>Cycles</source>
        <translation>Cycles</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="154"/>
        <source>Samples</source>
        <translation>Samples</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="169"/>
        <source>Mean forward force, b = %1 deg</source>
        <translation>Mean forward force, b = %1 deg</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="152"/>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="169"/>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="170"/>
        <source>f (Hz)</source>
        <translation>f (Hz)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="152"/>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="169"/>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="170"/>
        <source>a (deg)</source>
        <translation>a (deg)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="169"/>
        <source>forward (N)</source>
        <translation>forward (N)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="170"/>
        <source>Mean side force, b = %1 deg</source>
        <translation>Mean side force, b = %1 deg</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="170"/>
        <source>lateral (N)</source>
        <translation>lateral (N)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="215"/>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="220"/>
        <source>Export results CSV</source>
        <translation>Export results CSV</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="217"/>
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="226"/>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="229"/>
        <source>Export heatmaps</source>
        <translation>Export heatmaps</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="226"/>
        <source>Images (*.png *.svg)</source>
        <translation>Images (*.png *.svg)</translation>
    </message>
</context>
<context>
    <name>finlab::ui::SweepRunPage</name>
    <message>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="25"/>
        <source>Run</source>
        <translation>Run</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="26"/>
        <source>Each test settles, then its forward and side force are averaged over whole cycles and journalled.</source>
        <translation>Each test settles, then its forward and side force are averaged over whole cycles and journalled.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="31"/>
        <source>%v of %m tests</source>
        <translation>%v of %m tests</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="32"/>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="125"/>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="185"/>
        <source>Pause</source>
        <translation>Pause</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="33"/>
        <source>Abort</source>
        <translation>Abort</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="36"/>
        <source>Forward force of the test in progress</source>
        <translation>Forward force of the test in progress</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="38"/>
        <source>forward (N)</source>
        <translation>forward (N)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="39"/>
        <source>cycle mean (N)</source>
        <translation>cycle mean (N)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="40"/>
        <source>t (s)</source>
        <translation>t (s)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="40"/>
        <source>N</source>
        <translation>N</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="85"/>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="115"/>
        <source>Cannot start: %1</source>
        <translation>Cannot start: %1</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="127"/>
        <source>Taring and starting in %1…</source>
        <translation>Taring and starting in %1…</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="139"/>
        <source>%1 of %2 tests; tank time %3, about %4 left.</source>
        <translation>%1 of %2 tests; tank time %3, about %4 left.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="145"/>
        <source>Last: a %1, b %2, f %3 → forward %4 N, lateral %5 N.</source>
        <translation>Last: a %1, b %2, f %3 → forward %4 N, lateral %5 N.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="153"/>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="189"/>
        <source>Paused: the tail is centred.</source>
        <translation>Paused: the tail is centred.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="171"/>
        <source>Commanded now: nothing; the rig stopped the tail and it stays centred until the device is back.</source>
        <translation>Commanded now: nothing; the rig stopped the tail and it stays centred until the device is back.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="173"/>
        <source>Commanded now: a = %1 deg, b = %2 deg, f = %3 Hz</source>
        <translation>Commanded now: a = %1 deg, b = %2 deg, f = %3 Hz</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="188"/>
        <source>Resume</source>
        <translation>Resume</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="211"/>
        <source>The sweep failed: %1. The tail is centred; %2 tests are kept in %3.</source>
        <translation>The sweep failed: %1. The tail is centred; %2 tests are kept in %3.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="214"/>
        <source>Interrupted after %1 tests; the tail is centred. Continue with Experiments &gt; Resume a session… or: finlab sweep --out %2 --resume</source>
        <translation>Interrupted after %1 tests; the tail is centred. Continue with Experiments &gt; Resume a session… or: finlab sweep --out %2 --resume</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="221"/>
        <source>Completed: %1 tests in %2.</source>
        <translation>Completed: %1 tests in %2.</translation>
    </message>
</context>
<context>
    <name>finlab::ui::SweepWizard</name>
    <message>
        <location filename="../ui/wizards/sweep_wizard.cpp" line="23"/>
        <source>Sweep</source>
        <translation>Sweep</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_wizard.cpp" line="43"/>
        <source>Connect the rig the session was recorded on first.</source>
        <translation>Connect the rig the session was recorded on first.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_wizard.cpp" line="76"/>
        <source>%1/metadata.json: the session was started with %2 = %3, the connected rig has %4; connect the same rig to resume it.</source>
        <translation>%1/metadata.json: the session was started with %2 = %3, the connected rig has %4; connect the same rig to resume it.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_wizard.cpp" line="96"/>
        <source>%1: not a sweep session (no metadata.json)</source>
        <translation>%1: not a sweep session (no metadata.json)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_wizard.cpp" line="62"/>
        <source>The sweep in %1 is complete (%2 tests): nothing is left to resume.</source>
        <translation>The sweep in %1 is complete (%2 tests): nothing is left to resume.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_wizard.cpp" line="106"/>
        <source>%1: plan: %2</source>
        <translation>%1: plan: %2</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_wizard.cpp" line="113"/>
        <source>%1: the session has no completed test yet</source>
        <translation>%1: the session has no completed test yet</translation>
    </message>
</context>
<context>
    <name>finlab::ui::TailPanel</name>
    <message>
        <location filename="../ui/tail_panel.cpp" line="116"/>
        <source>Largest a at b = %1°, f = %2 Hz: %3° (a + |b| ≤ %4°, a·f ≤ %5 °·Hz)</source>
        <translation>Largest a at b = %1°, f = %2 Hz: %3° (a + |b| ≤ %4°, a·f ≤ %5 °·Hz)</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="132"/>
        <source>Refused: %1</source>
        <translation>Refused: %1</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="135"/>
        <source>Flapping: a = %1°, b = %2°, f = %3 Hz</source>
        <translation>Flapping: a = %1°, b = %2°, f = %3 Hz</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="142"/>
        <source>Tail centred</source>
        <translation>Tail centred</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="151"/>
        <source>Apply</source>
        <translation>Apply</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="151"/>
        <source>Start flapping</source>
        <translation>Start flapping</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="163"/>
        <source>a (deg)</source>
        <translation>a (deg)</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="164"/>
        <source>b (deg)</source>
        <translation>b (deg)</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="165"/>
        <source>f (Hz)</source>
        <translation>f (Hz)</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="166"/>
        <source>Amplitude of the tail&apos;s oscillation</source>
        <translation>Amplitude of the tail&apos;s oscillation</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="168"/>
        <source>Offset of the oscillation: steers the robot left or right</source>
        <translation>Offset of the oscillation: steers the robot left or right</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="170"/>
        <source>Flapping frequency</source>
        <translation>Flapping frequency</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="172"/>
        <source>The rig&apos;s limits for the current offset and frequency</source>
        <translation>The rig&apos;s limits for the current offset and frequency</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="173"/>
        <source>Why the rig would refuse this command</source>
        <translation>Why the rig would refuse this command</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="174"/>
        <source>Stop flapping</source>
        <translation>Stop flapping</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="175"/>
        <source>Stop flapping and centre the tail</source>
        <translation>Stop flapping and centre the tail</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="176"/>
        <source>Send a, b, f to the tail (phase-continuous when already flapping)</source>
        <translation>Send a, b, f to the tail (phase-continuous when already flapping)</translation>
    </message>
</context>
<context>
    <name>finlab::ui::TowControls</name>
    <message>
        <location filename="../ui/tow_controls.cpp" line="67"/>
        <source>Tow stopped</source>
        <translation>Tow stopped</translation>
    </message>
    <message>
        <location filename="../ui/tow_controls.cpp" line="74"/>
        <source>Tow refused: %1</source>
        <translation>Tow refused: %1</translation>
    </message>
    <message>
        <location filename="../ui/tow_controls.cpp" line="77"/>
        <source>Towing at %1 m/s for %2 s</source>
        <translation>Towing at %1 m/s for %2 s</translation>
    </message>
    <message>
        <location filename="../ui/tow_controls.cpp" line="85"/>
        <source>Stop tow</source>
        <translation>Stop tow</translation>
    </message>
    <message>
        <location filename="../ui/tow_controls.cpp" line="85"/>
        <location filename="../ui/tow_controls.cpp" line="104"/>
        <source>Tow</source>
        <translation>Tow</translation>
    </message>
    <message>
        <location filename="../ui/tow_controls.cpp" line="91"/>
        <source>Travels %1 m of the tank&apos;s %2 m</source>
        <translation>Travels %1 m of the tank&apos;s %2 m</translation>
    </message>
    <message>
        <location filename="../ui/tow_controls.cpp" line="105"/>
        <source>Speed along the fish&apos;s heading at which the rig is towed through the tank (a simulated current)</source>
        <translation>Speed along the fish&apos;s heading at which the rig is towed through the tank (a simulated current)</translation>
    </message>
    <message>
        <location filename="../ui/tow_controls.cpp" line="106"/>
        <source>How long the tow lasts; it stops by itself then</source>
        <translation>How long the tow lasts; it stops by itself then</translation>
    </message>
    <message>
        <location filename="../ui/tow_controls.cpp" line="107"/>
        <source>Tow the rig at this speed for this time, or stop the tow</source>
        <translation>Tow the rig at this speed for this time, or stop the tow</translation>
    </message>
    <message>
        <location filename="../ui/tow_controls.cpp" line="108"/>
        <source>How far the tow takes the fish, against the tank&apos;s length</source>
        <translation>How far the tow takes the fish, against the tank&apos;s length</translation>
    </message>
</context>
<context>
    <name>finlab::ui::TuningPanel</name>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="198"/>
        <source>K %1 N/deg, τ %2 s, L %3 s</source>
        <translation>K %1 N/deg, τ %2 s, L %3 s</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="380"/>
        <source>Load a FOPDT model (a fit-step JSON, or Tune this model… in the model view)</source>
        <translation>Load a FOPDT model (a fit-step JSON, or Tune this model… in the model view)</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="399"/>
        <source> rad/s</source>
        <translation> rad/s</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="400"/>
        <source> deg/N</source>
        <translation> deg/N</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="401"/>
        <location filename="../ui/tuning/tuning_panel.cpp" line="403"/>
        <location filename="../ui/tuning/tuning_panel.cpp" line="404"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="405"/>
        <source> N</source>
        <translation> N</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="409"/>
        <location filename="../ui/tuning/tuning_panel.cpp" line="410"/>
        <source>UNSTABLE: the loop has no positive phase margin or a gain margin below 1</source>
        <translation>UNSTABLE: the loop has no positive phase margin or a gain margin below 1</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="366"/>
        <location filename="../ui/tuning/tuning_panel.cpp" line="367"/>
        <source>reference</source>
        <translation>reference</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="366"/>
        <location filename="../ui/tuning/tuning_panel.cpp" line="367"/>
        <source>force on the model</source>
        <translation>force on the model</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="419"/>
        <source>Simulated step to %1 N</source>
        <translation>Simulated step to %1 N</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="420"/>
        <source>Simulated half-sine %1 → %2 N, period %3 s</source>
        <translation>Simulated half-sine %1 → %2 N, period %3 s</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="371"/>
        <source>t (s)</source>
        <translation>t (s)</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="361"/>
        <source>Simulated step</source>
        <translation>Simulated step</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="361"/>
        <source>Simulated half-sine</source>
        <translation>Simulated half-sine</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="371"/>
        <source>force (N)</source>
        <translation>force (N)</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="449"/>
        <source>Load a FOPDT model first</source>
        <translation>Load a FOPDT model first</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="458"/>
        <source>Paper %1</source>
        <translation>Paper %1</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="459"/>
        <source>%1 by hand</source>
        <translation>%1 by hand</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="474"/>
        <source>The feedforward needs a static model: load a finlab fit JSON</source>
        <translation>The feedforward needs a static model: load a finlab fit JSON</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="489"/>
        <source>Open a FOPDT model</source>
        <translation>Open a FOPDT model</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="489"/>
        <location filename="../ui/tuning/tuning_panel.cpp" line="497"/>
        <source>Model JSON (*.json)</source>
        <translation>Model JSON (*.json)</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="497"/>
        <source>Open a static model</source>
        <translation>Open a static model</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="515"/>
        <source>SIMC (Skogestad)</source>
        <translation>SIMC (Skogestad)</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="516"/>
        <source>IMC</source>
        <translation>IMC</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="517"/>
        <source>AMIGO</source>
        <translation>AMIGO</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="518"/>
        <source>Ziegler–Nichols, step response</source>
        <translation>Ziegler–Nichols, step response</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="519"/>
        <source>Ziegler–Nichols, ultimate cycle</source>
        <translation>Ziegler–Nichols, ultimate cycle</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="520"/>
        <source>Cohen–Coon</source>
        <translation>Cohen–Coon</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="522"/>
        <source>IMC with the Smith predictor</source>
        <translation>IMC with the Smith predictor</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="523"/>
        <source>By hand</source>
        <translation>By hand</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="531"/>
        <source>The paper&apos;s %1, Kp %2</source>
        <translation>The paper&apos;s %1, Kp %2</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="532"/>
        <source>The paper&apos;s %1, Kp %2, Ki %3</source>
        <translation>The paper&apos;s %1, Kp %2, Ki %3</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="540"/>
        <source>The gains as typed: finlab track --gains KP,KI,KD</source>
        <translation>The gains as typed: finlab track --gains KP,KI,KD</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="542"/>
        <source>On the command line: finlab tune --smith</source>
        <translation>On the command line: finlab tune --smith</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="544"/>
        <location filename="../ui/tuning/tuning_panel.cpp" line="573"/>
        <source>On the command line: finlab track --controller %1</source>
        <translation>On the command line: finlab track --controller %1</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="545"/>
        <source>On the command line: finlab tune --rule %1</source>
        <translation>On the command line: finlab tune --rule %1</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="550"/>
        <source>Model K e^(−Ls) / (τs + 1)</source>
        <translation>Model K e^(−Ls) / (τs + 1)</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="552"/>
        <source>No model</source>
        <translation>No model</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="553"/>
        <source>Load FOPDT model…</source>
        <translation>Load FOPDT model…</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="554"/>
        <source>Controller (parallel form, seconds)</source>
        <translation>Controller (parallel form, seconds)</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="555"/>
        <source>Type</source>
        <translation>Type</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="556"/>
        <source>Tuning</source>
        <translation>Tuning</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="557"/>
        <source>Kp (deg/N)</source>
        <translation>Kp (deg/N)</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="557"/>
        <source>Ki (deg/(N s))</source>
        <translation>Ki (deg/(N s))</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="557"/>
        <source>Kd (deg s/N)</source>
        <translation>Kd (deg s/N)</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="557"/>
        <source>Tf (s)</source>
        <translation>Tf (s)</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="559"/>
        <source>Feedforward (static model inverse)</source>
        <translation>Feedforward (static model inverse)</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="560"/>
        <source>Dead-time compensation (Smith predictor)</source>
        <translation>Dead-time compensation (Smith predictor)</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="561"/>
        <source>Load static model…</source>
        <translation>Load static model…</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="563"/>
        <source>On the rig the feedforward inverts a finlab fit model; on the simulated model it is r / K.</source>
        <translation>On the rig the feedforward inverts a finlab fit model; on the simulated model it is r / K.</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="564"/>
        <source>Loop on the model</source>
        <translation>Loop on the model</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="583"/>
        <source>The tuning rules of finlab tune, IMC on the delay-free model with the Smith predictor, the paper&apos;s gains, or by hand (edit the gains)</source>
        <translation>The tuning rules of finlab tune, IMC on the delay-free model with the Smith predictor, the paper&apos;s gains, or by hand (edit the gains)</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="521"/>
        <location filename="../ui/tuning/tuning_panel.cpp" line="565"/>
        <source>Phase margin</source>
        <translation>Phase margin</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="197"/>
        <source>from %1 to %2</source>
        <translation>from %1 to %2</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="565"/>
        <source>Gain margin</source>
        <translation>Gain margin</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="565"/>
        <source>Ms</source>
        <translation>Ms</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="565"/>
        <source>Crossover</source>
        <translation>Crossover</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="565"/>
        <source>Ultimate gain</source>
        <translation>Ultimate gain</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="566"/>
        <source>Ultimate period</source>
        <translation>Ultimate period</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="566"/>
        <source>Step overshoot</source>
        <translation>Step overshoot</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="566"/>
        <source>Step rise (10–90 %)</source>
        <translation>Step rise (10–90 %)</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="567"/>
        <source>Step settling (2 %)</source>
        <translation>Step settling (2 %)</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="567"/>
        <source>Half-sine RMSE</source>
        <translation>Half-sine RMSE</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="569"/>
        <source>Read a FOPDT model: the JSON of finlab fit-step or of the model view</source>
        <translation>Read a FOPDT model: the JSON of finlab fit-step or of the model view</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="582"/>
        <source>P, PI or PID, parallel form: u = Kp e + Ki ∫e dt + Kd de/dt</source>
        <translation>P, PI or PID, parallel form: u = Kp e + Ki ∫e dt + Kd de/dt</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="585"/>
        <source>Add the static model&apos;s inverse to the command (the ff- controllers of finlab track)</source>
        <translation>Add the static model&apos;s inverse to the command (the ff- controllers of finlab track)</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="586"/>
        <source>Feed the controller the force the model predicts once its dead time has passed (the smith- controllers of finlab track); the margins are those of the loop with the predictor</source>
        <translation>Feed the controller the force the model predicts once its dead time has passed (the smith- controllers of finlab track); the margins are those of the loop with the predictor</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="588"/>
        <source>Read a static model (finlab fit JSON) for the feedforward on the rig</source>
        <translation>Read a static model (finlab fit JSON) for the feedforward on the rig</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="589"/>
        <source>Proportional gain, deg of amplitude per N of error</source>
        <translation>Proportional gain, deg of amplitude per N of error</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="590"/>
        <source>Integral gain, deg per N·s</source>
        <translation>Integral gain, deg per N·s</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="591"/>
        <source>Derivative gain, deg·s per N</source>
        <translation>Derivative gain, deg·s per N</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="592"/>
        <source>Derivative filter time constant (0: Td / 10)</source>
        <translation>Derivative filter time constant (0: Td / 10)</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="593"/>
        <source>Closed-loop step response simulated on the model, delay exact</source>
        <translation>Closed-loop step response simulated on the model, delay exact</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="594"/>
        <source>Closed-loop response to the half-sine reference simulated on the model</source>
        <translation>Closed-loop response to the half-sine reference simulated on the model</translation>
    </message>
</context>
</TS>
