<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="es_ES">
<context>
    <name>OutageText</name>
    <message>
        <location filename="../ui/wizards/outage_text.cpp" line="10"/>
        <source>The rig has lost a device: %1. The tail is centred; the tare is taken again when it is back (waiting up to two minutes).</source>
        <translation>El banco ha perdido un dispositivo: %1. La cola está centrada; la tara se repite cuando vuelva (se espera hasta dos minutos).</translation>
    </message>
    <message>
        <location filename="../ui/wizards/outage_text.cpp" line="12"/>
        <source>The rig has lost a device: %1. The tail is centred; the test in progress is run again when it is back (waiting up to two minutes).</source>
        <translation>El banco ha perdido un dispositivo: %1. La cola está centrada; el ensayo en curso se repite cuando vuelva (se espera hasta dos minutos).</translation>
    </message>
    <message>
        <location filename="../ui/wizards/outage_text.cpp" line="20"/>
        <source>The device is back: taring again.</source>
        <translation>El dispositivo ha vuelto: se repite la tara.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/outage_text.cpp" line="21"/>
        <source>The device is back: running the interrupted test again.</source>
        <translation>El dispositivo ha vuelto: se repite el ensayo interrumpido.</translation>
    </message>
</context>
<context>
    <name>RunFolder</name>
    <message>
        <location filename="../ui/wizards/run_folder.cpp" line="16"/>
        <source>Folder: cannot create %1.</source>
        <translation>Carpeta: no se puede crear %1.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/run_folder.cpp" line="20"/>
        <source>Folder: %1 is there and is not a session&apos;s lock; remove it, or choose another folder.</source>
        <translation>Carpeta: %1 existe y no es el bloqueo de una sesión; bórrelo o elija otra carpeta.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/run_folder.cpp" line="23"/>
        <source>program</source>
        <translation>programa</translation>
    </message>
    <message>
        <location filename="../ui/wizards/run_folder.cpp" line="24"/>
        <source>Folder: %1 is being written by another %2 (process %3 on %4); wait for it to end, or choose another folder.</source>
        <translation>Carpeta: otro %2 está escribiendo en %1 (proceso %3 en %4); espere a que termine o elija otra carpeta.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/run_folder.cpp" line="33"/>
        <source>Folder: %1 already holds a sweep; continue it with Experiments &gt; Resume a session…, or choose another folder.</source>
        <translation>Carpeta: %1 ya contiene un barrido; continúelo con Experimentos &gt; Reanudar una sesión… o elija otra carpeta.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/run_folder.cpp" line="37"/>
        <source>Folder: %1 already holds a session (%2); choose another folder.</source>
        <translation>Carpeta: %1 ya contiene una sesión (%2); elija otra carpeta.</translation>
    </message>
</context>
<context>
    <name>finlab::ui::ChartView</name>
    <message>
        <location filename="../ui/plot/chart_view.cpp" line="53"/>
        <source>%1: the file name must end in .png, .svg or .pdf</source>
        <translation>%1: el nombre del archivo debe terminar en .png, .svg o .pdf</translation>
    </message>
    <message>
        <location filename="../ui/plot/chart_view.cpp" line="57"/>
        <source>%1: the size %2 x %3 is outside 16..20000 pixels</source>
        <translation>%1: el tamaño %2 x %3 está fuera de 16..20000 píxeles</translation>
    </message>
    <message>
        <location filename="../ui/plot/chart_view.cpp" line="92"/>
        <source>%1: cannot write the image</source>
        <translation>%1: no se puede escribir la imagen</translation>
    </message>
</context>
<context>
    <name>finlab::ui::ExperimentsMenu</name>
    <message>
        <location filename="../ui/wizards/experiments_menu.cpp" line="35"/>
        <source>E&amp;xperiments</source>
        <translation>E&amp;xperimentos</translation>
    </message>
    <message>
        <location filename="../ui/wizards/experiments_menu.cpp" line="36"/>
        <source>&amp;Sweep…</source>
        <translation>&amp;Barrido…</translation>
    </message>
    <message>
        <location filename="../ui/wizards/experiments_menu.cpp" line="37"/>
        <source>&amp;Resume a session…</source>
        <translation>&amp;Reanudar una sesión…</translation>
    </message>
    <message>
        <location filename="../ui/wizards/experiments_menu.cpp" line="38"/>
        <source>&amp;Modulated sweep…</source>
        <translation>Barrido &amp;modulado…</translation>
    </message>
    <message>
        <location filename="../ui/wizards/experiments_menu.cpp" line="39"/>
        <source>S&amp;tep test…</source>
        <translation>Ensayo de &amp;escalón…</translation>
    </message>
    <message>
        <location filename="../ui/wizards/experiments_menu.cpp" line="56"/>
        <source>Resume a sweep session</source>
        <translation>Reanudar una sesión de barrido</translation>
    </message>
    <message>
        <location filename="../ui/wizards/experiments_menu.cpp" line="62"/>
        <location filename="../ui/wizards/experiments_menu.cpp" line="72"/>
        <source>Resume a session</source>
        <translation>Reanudar una sesión</translation>
    </message>
    <message>
        <location filename="../ui/wizards/experiments_menu.cpp" line="63"/>
        <source>The sweep in %1 is complete: nothing is left to run. Its results open instead.</source>
        <translation>El barrido en %1 está completo: no queda nada por ejecutar. Se abren sus resultados.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/experiments_menu.cpp" line="85"/>
        <source>Sweep results</source>
        <translation>Resultados del barrido</translation>
    </message>
</context>
<context>
    <name>finlab::ui::ExportDialog</name>
    <message>
        <location filename="../ui/export_dialog.cpp" line="17"/>
        <source>Export plot image</source>
        <translation>Exportar imagen del gráfico</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="17"/>
        <source>Export plot data</source>
        <translation>Exportar datos del gráfico</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="20"/>
        <source>File to write: .png, .svg or .pdf</source>
        <translation>Archivo a escribir: .png, .svg o .pdf</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="20"/>
        <source>CSV file to write</source>
        <translation>Archivo CSV a escribir</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="21"/>
        <source>Browse…</source>
        <translation>Examinar…</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="22"/>
        <source>Choose the file</source>
        <translation>Elegir el archivo</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="24"/>
        <source>Images (*.png *.svg *.pdf)</source>
        <translation>Imágenes (*.png *.svg *.pdf)</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="24"/>
        <source>CSV files (*.csv)</source>
        <translation>Archivos CSV (*.csv)</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="33"/>
        <source>File:</source>
        <translation>Archivo:</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="39"/>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="43"/>
        <source>Width of the image (points for PDF)</source>
        <translation>Ancho de la imagen (puntos en PDF)</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="44"/>
        <source>Height of the image (points for PDF)</source>
        <translation>Alto de la imagen (puntos en PDF)</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="45"/>
        <source>Width:</source>
        <translation>Ancho:</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="46"/>
        <source>Height:</source>
        <translation>Alto:</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="48"/>
        <source>Visible range</source>
        <translation>Rango visible</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="49"/>
        <source>Whole history</source>
        <translation>Todo el historial</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="51"/>
        <source>Only the rows inside the plot&apos;s time axis</source>
        <translation>Solo las filas dentro del eje de tiempo del gráfico</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="52"/>
        <source>Every row the plot holds</source>
        <translation>Todas las filas del gráfico</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="53"/>
        <source>Rows:</source>
        <translation>Filas:</translation>
    </message>
</context>
<context>
    <name>finlab::ui::FinComparisonView</name>
    <message>
        <location filename="../ui/sessions/fin_comparison_view.cpp" line="60"/>
        <source>no such row</source>
        <translation>no existe esa fila</translation>
    </message>
    <message>
        <location filename="../ui/sessions/fin_comparison_view.cpp" line="77"/>
        <location filename="../ui/sessions/fin_comparison_view.cpp" line="120"/>
        <source>Note saved in %1</source>
        <translation>Nota guardada en %1</translation>
    </message>
    <message>
        <location filename="../ui/sessions/fin_comparison_view.cpp" line="79"/>
        <location filename="../ui/sessions/fin_comparison_view.cpp" line="122"/>
        <source>Fin note</source>
        <translation>Nota de la aleta</translation>
    </message>
    <message>
        <location filename="../ui/sessions/fin_comparison_view.cpp" line="92"/>
        <source>%1 (interrupted)</source>
        <translation>%1 (interrumpido)</translation>
    </message>
    <message>
        <location filename="../ui/sessions/fin_comparison_view.cpp" line="112"/>
        <source>not tried</source>
        <translation>sin probar</translation>
    </message>
    <message>
        <location filename="../ui/sessions/fin_comparison_view.cpp" line="112"/>
        <source>yes</source>
        <translation>sí</translation>
    </message>
    <message>
        <location filename="../ui/sessions/fin_comparison_view.cpp" line="112"/>
        <source>no</source>
        <translation>no</translation>
    </message>
    <message>
        <location filename="../ui/sessions/fin_comparison_view.cpp" line="113"/>
        <source>Does the robot swim with this fin? Saved in the session&apos;s folder</source>
        <translation>¿Nada el robot con esta aleta? Se guarda en la carpeta de la sesión</translation>
    </message>
    <message>
        <location filename="../ui/sessions/fin_comparison_view.cpp" line="134"/>
        <source>Mean forward force at each fin&apos;s best regime</source>
        <translation>Fuerza de avance media en el mejor régimen de cada aleta</translation>
    </message>
    <message>
        <location filename="../ui/sessions/fin_comparison_view.cpp" line="135"/>
        <source>fin (thickness in mm, size)</source>
        <translation>aleta (grosor en mm, tamaño)</translation>
    </message>
    <message>
        <location filename="../ui/sessions/fin_comparison_view.cpp" line="136"/>
        <source>force (N)</source>
        <translation>fuerza (N)</translation>
    </message>
    <message>
        <location filename="../ui/sessions/fin_comparison_view.cpp" line="137"/>
        <source>measured</source>
        <translation>medido</translation>
    </message>
    <message>
        <location filename="../ui/sessions/fin_comparison_view.cpp" line="138"/>
        <source>paper</source>
        <translation>artículo</translation>
    </message>
    <message>
        <location filename="../ui/sessions/fin_comparison_view.cpp" line="165"/>
        <source>Select sweep sessions recorded with different fins in the Sessions tab and press Compare fins. Each row is the best regime the sweep found; the paper&apos;s value is shown for the simulated rig. Swims and Note are yours: they are saved in the session&apos;s folder (fin_note.json).</source>
        <translation>Seleccione en la pestaña Sesiones barridos grabados con aletas distintas y pulse Comparar aletas. Cada fila es el mejor régimen que encontró el barrido; en el banco simulado se muestra el valor del artículo. «¿Nada?» y «Nota» son suyas: se guardan en la carpeta de la sesión (fin_note.json).</translation>
    </message>
    <message>
        <location filename="../ui/sessions/fin_comparison_view.cpp" line="168"/>
        <source>Mean forward force at each fin&apos;s best regime; on the simulated rig the paper&apos;s value beside it</source>
        <translation>Fuerza de avance media en el mejor régimen de cada aleta; en el banco simulado, el valor del artículo al lado</translation>
    </message>
    <message>
        <location filename="../ui/sessions/fin_comparison_view.cpp" line="169"/>
        <source>Fin</source>
        <translation>Aleta</translation>
    </message>
    <message>
        <location filename="../ui/sessions/fin_comparison_view.cpp" line="169"/>
        <source>Rig</source>
        <translation>Banco</translation>
    </message>
    <message>
        <location filename="../ui/sessions/fin_comparison_view.cpp" line="169"/>
        <source>Tests</source>
        <translation>Pruebas</translation>
    </message>
    <message>
        <location filename="../ui/sessions/fin_comparison_view.cpp" line="169"/>
        <source>a (deg)</source>
        <translation>a (grados)</translation>
    </message>
    <message>
        <location filename="../ui/sessions/fin_comparison_view.cpp" line="169"/>
        <source>b (deg)</source>
        <translation>b (grados)</translation>
    </message>
    <message>
        <location filename="../ui/sessions/fin_comparison_view.cpp" line="169"/>
        <source>f (Hz)</source>
        <translation>f (Hz)</translation>
    </message>
    <message>
        <location filename="../ui/sessions/fin_comparison_view.cpp" line="170"/>
        <source>Forward (N)</source>
        <translation>Avance (N)</translation>
    </message>
    <message>
        <location filename="../ui/sessions/fin_comparison_view.cpp" line="170"/>
        <source>Paper (N)</source>
        <translation>Artículo (N)</translation>
    </message>
    <message>
        <location filename="../ui/sessions/fin_comparison_view.cpp" line="170"/>
        <source>Swims</source>
        <translation>¿Nada?</translation>
    </message>
    <message>
        <location filename="../ui/sessions/fin_comparison_view.cpp" line="170"/>
        <source>Note</source>
        <translation>Nota</translation>
    </message>
</context>
<context>
    <name>finlab::ui::HeatmapView</name>
    <message>
        <location filename="../ui/wizards/heatmap_view.cpp" line="190"/>
        <source>%1: the file name must end in .png or .svg</source>
        <translation>%1: el nombre del archivo debe terminar en .png o .svg</translation>
    </message>
    <message>
        <location filename="../ui/wizards/heatmap_view.cpp" line="217"/>
        <source>%1: cannot write the image</source>
        <translation>%1: no se puede escribir la imagen</translation>
    </message>
</context>
<context>
    <name>finlab::ui::MainWindow</name>
    <message>
        <location filename="../ui/main_window.cpp" line="89"/>
        <source>Rig error, tail centred: %1</source>
        <translation>Error del banco, cola centrada: %1</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="92"/>
        <source>Rig outage, tail stopped: %1. Waiting up to two minutes for it to return.</source>
        <translation>Corte del equipo, cola detenida: %1. Esperando hasta dos minutos a que vuelva.</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="93"/>
        <source>The rig is back; samples flow again. The tail stays centred until you start it.</source>
        <translation>El equipo ha vuelto; las muestras llegan de nuevo. La cola sigue centrada hasta que la ponga en marcha.</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="241"/>
        <source>Apply</source>
        <translation>Aplicar</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="243"/>
        <source>Stop recording</source>
        <translation>Detener grabación</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="249"/>
        <source>Stopped: tail centred</source>
        <translation>Detenido: cola centrada</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="259"/>
        <source>%1: cannot create the folder</source>
        <translation>%1: no se puede crear la carpeta</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="294"/>
        <location filename="../ui/main_window.cpp" line="307"/>
        <source>Saved %1</source>
        <translation>Guardado %1</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="296"/>
        <location filename="../ui/main_window.cpp" line="309"/>
        <source>Export</source>
        <translation>Exportar</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="347"/>
        <location filename="../ui/main_window.cpp" line="446"/>
        <source>About FinLab</source>
        <translation>Acerca de FinLab</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="348"/>
        <source>&lt;h3&gt;FinLab&lt;/h3&gt;&lt;p&gt;Identifying and controlling the thrust of a fish-inspired robot&apos;s flapping tail on a force-sensor rig.&lt;/p&gt;&lt;p&gt;%1&lt;/p&gt;</source>
        <translation>&lt;h3&gt;FinLab&lt;/h3&gt;&lt;p&gt;Identificación y control del empuje de la cola oscilante de un robot inspirado en peces, en un banco con sensor de fuerza.&lt;/p&gt;&lt;p&gt;%1&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="393"/>
        <source>Close FinLab?</source>
        <translation>¿Cerrar FinLab?</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="394"/>
        <source>Rig runs of the tuning panel that could not be saved: %1. Closing loses them. Close anyway?</source>
        <translation>Ejecuciones en el banco del panel de ajuste del controlador que no se pudieron guardar: %1. Al cerrar se pierden. ¿Cerrar de todos modos?</translation>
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
        <translation>Banco</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="424"/>
        <source>Tail</source>
        <translation>Cola</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="424"/>
        <source>Recording</source>
        <translation>Grabación</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="424"/>
        <source>Force vector</source>
        <translation>Vector de fuerza</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="424"/>
        <source>Statistics</source>
        <translation>Estadísticas</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="427"/>
        <source>&amp;File</source>
        <translation>&amp;Archivo</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="427"/>
        <source>&amp;Rig</source>
        <translation>&amp;Banco</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="427"/>
        <source>&amp;Tail</source>
        <translation>&amp;Cola</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="427"/>
        <source>&amp;View</source>
        <translation>&amp;Ver</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="427"/>
        <source>&amp;Help</source>
        <translation>A&amp;yuda</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="427"/>
        <source>&amp;Language</source>
        <translation>&amp;Idioma</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="435"/>
        <source>STOP</source>
        <translation>PARAR</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="435"/>
        <source>Stop flapping and centre the tail (Esc)</source>
        <translation>Parar la oscilación y centrar la cola (Esc)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="238"/>
        <source>Disconnect</source>
        <translation>Desconectar</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="238"/>
        <source>Connect</source>
        <translation>Conectar</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="436"/>
        <source>Connect to the rig chosen in the Rig panel, or disconnect (Ctrl+K)</source>
        <translation>Conectar al banco elegido en el panel Banco, o desconectar (Ctrl+K)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="437"/>
        <source>Tare</source>
        <translation>Tara</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="437"/>
        <source>Zero the sensor with the tail held still (Ctrl+T)</source>
        <translation>Poner a cero el sensor con la cola quieta (Ctrl+T)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="241"/>
        <source>Start flapping</source>
        <translation>Empezar a oscilar</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="438"/>
        <source>Send a, b, f from the Tail panel (F5)</source>
        <translation>Enviar a, b, f del panel Cola (F5)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="243"/>
        <source>Record</source>
        <translation>Grabar</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="439"/>
        <source>Start or stop recording into a session folder (Ctrl+R)</source>
        <translation>Empezar o detener la grabación en una carpeta de sesión (Ctrl+R)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="440"/>
        <source>Open recording…</source>
        <translation>Abrir grabación…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="440"/>
        <source>Open a recorded CSV and replay it (Ctrl+O)</source>
        <translation>Abrir un CSV grabado y reproducirlo (Ctrl+O)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="441"/>
        <source>Export plot image…</source>
        <translation>Exportar imagen del gráfico…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="441"/>
        <source>Save the active plot as PNG, SVG or PDF (Ctrl+E)</source>
        <translation>Guardar el gráfico activo como PNG, SVG o PDF (Ctrl+E)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="442"/>
        <source>Export plot data…</source>
        <translation>Exportar datos del gráfico…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="442"/>
        <source>Save the data of the active plot as CSV (Ctrl+Shift+E)</source>
        <translation>Guardar los datos del gráfico activo como CSV (Ctrl+Mayús+E)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="443"/>
        <source>Pause plots</source>
        <translation>Pausar gráficos</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="443"/>
        <source>Freeze or resume the plots (Space)</source>
        <translation>Congelar o reanudar los gráficos (Espacio)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="444"/>
        <source>Follow latest</source>
        <translation>Seguir lo último</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="444"/>
        <source>Undo zoom and pan (Home)</source>
        <translation>Deshacer zoom y desplazamiento (Inicio)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="445"/>
        <source>Quit</source>
        <translation>Salir</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="445"/>
        <source>Centre the tail, close the rig and quit (Ctrl+Q)</source>
        <translation>Centrar la cola, cerrar el banco y salir (Ctrl+Q)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="446"/>
        <source>Versions of FinLab and its libraries (F1)</source>
        <translation>Versiones de FinLab y sus bibliotecas (F1)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="447"/>
        <source>Sessions…</source>
        <translation>Sesiones…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="447"/>
        <source>Past sessions: open, report, compare fins (Ctrl+Shift+O)</source>
        <translation>Sesiones anteriores: abrir, informe, comparar aletas (Ctrl+Mayús+O)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="448"/>
        <source>System language</source>
        <translation>Idioma del sistema</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="448"/>
        <source>Follow the system&apos;s language</source>
        <translation>Seguir el idioma del sistema</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="451"/>
        <source>Stop</source>
        <translation>Parar</translation>
    </message>
    <message>
        <location filename="../ui/main_window_analysis.cpp" line="64"/>
        <source>&amp;Analysis</source>
        <translation>&amp;Análisis</translation>
    </message>
    <message>
        <location filename="../ui/main_window_analysis.cpp" line="65"/>
        <source>Models…</source>
        <translation>Modelos…</translation>
    </message>
    <message>
        <location filename="../ui/main_window_analysis.cpp" line="66"/>
        <source>Fitted static and FOPDT models of a session folder</source>
        <translation>Modelos estático y FOPDT ajustados de una carpeta de sesión</translation>
    </message>
    <message>
        <location filename="../ui/main_window_analysis.cpp" line="67"/>
        <source>Controller tuning…</source>
        <translation>Ajuste del controlador…</translation>
    </message>
    <message>
        <location filename="../ui/main_window_analysis.cpp" line="68"/>
        <source>Tune a controller on a FOPDT model and run it on the rig</source>
        <translation>Ajustar un controlador sobre un modelo FOPDT y ejecutarlo en el banco</translation>
    </message>
    <message>
        <location filename="../ui/main_window_analysis.cpp" line="69"/>
        <source>FinLab — Models</source>
        <translation>FinLab — Modelos</translation>
    </message>
    <message>
        <location filename="../ui/main_window_analysis.cpp" line="70"/>
        <source>FinLab — Controller tuning</source>
        <translation>FinLab — Ajuste del controlador</translation>
    </message>
</context>
<context>
    <name>finlab::ui::ModelView</name>
    <message>
        <location filename="../ui/models/model_view.cpp" line="57"/>
        <source>%1: not a folder</source>
        <translation>%1: no es una carpeta</translation>
    </message>
    <message>
        <location filename="../ui/models/model_view.cpp" line="98"/>
        <source>Open a session folder</source>
        <translation>Abrir una carpeta de sesión</translation>
    </message>
    <message>
        <location filename="../ui/models/model_view.cpp" line="115"/>
        <source>Open session…</source>
        <translation>Abrir sesión…</translation>
    </message>
    <message>
        <location filename="../ui/models/model_view.cpp" line="117"/>
        <source>No session: open a folder written by finlab sweep, modulate or step</source>
        <translation>Sin sesión: abra una carpeta escrita por finlab sweep, modulate o step</translation>
    </message>
    <message>
        <location filename="../ui/models/model_view.cpp" line="118"/>
        <source>Target</source>
        <translation>Objetivo</translation>
    </message>
    <message>
        <location filename="../ui/models/model_view.cpp" line="119"/>
        <source>forward force</source>
        <translation>fuerza de avance</translation>
    </message>
    <message>
        <location filename="../ui/models/model_view.cpp" line="120"/>
        <source>lateral force</source>
        <translation>fuerza lateral</translation>
    </message>
    <message>
        <location filename="../ui/models/model_view.cpp" line="121"/>
        <source>Static model (baskets)</source>
        <translation>Modelo estático (cestas)</translation>
    </message>
    <message>
        <location filename="../ui/models/model_view.cpp" line="122"/>
        <source>Step response (FOPDT)</source>
        <translation>Respuesta al escalón (FOPDT)</translation>
    </message>
    <message>
        <location filename="../ui/models/model_view.cpp" line="123"/>
        <source>Choose a session folder: a sweep (results.csv) or a step test or modulated run (samples.csv)</source>
        <translation>Elegir una carpeta de sesión: un barrido (results.csv) o un ensayo de escalón o una ejecución modulada (samples.csv)</translation>
    </message>
    <message>
        <location filename="../ui/models/model_view.cpp" line="124"/>
        <source>The force the models describe: forward (thrust) or lateral (side) force</source>
        <translation>La fuerza que describen los modelos: de avance (empuje) o lateral</translation>
    </message>
    <message>
        <location filename="../ui/models/model_view.cpp" line="126"/>
        <source>Show more tabs</source>
        <translation>Mostrar más pestañas</translation>
    </message>
</context>
<context>
    <name>finlab::ui::PlotView</name>
    <message>
        <location filename="../ui/plot/plot_view.cpp" line="356"/>
        <source>%1: the plot has no data</source>
        <translation>%1: el gráfico no tiene datos</translation>
    </message>
</context>
<context>
    <name>finlab::ui::PlotsPanel</name>
    <message>
        <location filename="../ui/plots_panel.cpp" line="170"/>
        <source>Time window:</source>
        <translation>Ventana:</translation>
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
        <translation>Todo el historial</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="174"/>
        <source>How much of the latest data the plots show</source>
        <translation>Cuánto de los datos más recientes muestran los gráficos</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="175"/>
        <source>Pause</source>
        <translation>Pausa</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="176"/>
        <source>Freeze the plots to read them; acquisition and recording go on (Space)</source>
        <translation>Congelar los gráficos para leerlos; la adquisición y la grabación continúan (Espacio)</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="177"/>
        <source>Follow</source>
        <translation>Seguir</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="178"/>
        <source>Undo zoom and pan and follow the latest data again (Home)</source>
        <translation>Deshacer zoom y desplazamiento y seguir de nuevo los últimos datos (Inicio)</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="179"/>
        <source>Export image…</source>
        <translation>Exportar imagen…</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="180"/>
        <source>Save the active plot as PNG, SVG or PDF at a chosen size</source>
        <translation>Guardar el gráfico activo como PNG, SVG o PDF al tamaño elegido</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="181"/>
        <source>Export data…</source>
        <translation>Exportar datos…</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="182"/>
        <source>Save the data behind the active plot (visible range or all) as CSV</source>
        <translation>Guardar los datos del gráfico activo (rango visible o todo) como CSV</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="183"/>
        <source>wheel: zoom · drag: pan · click / shift+click: cursors</source>
        <translation>rueda: zoom · arrastrar: desplazar · clic / mayús+clic: cursores</translation>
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
        <translation>fuerza (N)</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="189"/>
        <source>torque (N·m)</source>
        <translation>par (N·m)</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="193"/>
        <source>θ (deg)</source>
        <translation>θ (grados)</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="196"/>
        <source>Cycle-mean force (N), 0° = forward</source>
        <translation>Fuerza media por ciclo (N), 0° = adelante</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="186"/>
        <source>Raw forces</source>
        <translation>Fuerzas en bruto</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="188"/>
        <source>Raw torques</source>
        <translation>Momentos en bruto</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="190"/>
        <source>Forward and lateral force</source>
        <translation>Fuerza de avance y lateral</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="192"/>
        <source>Commanded tail angle</source>
        <translation>Ángulo de cola ordenado</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="194"/>
        <source>forward</source>
        <translation>avance</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="194"/>
        <source>lateral</source>
        <translation>lateral</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="194"/>
        <source>forward (cycle)</source>
        <translation>avance (ciclo)</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="194"/>
        <source>lateral (cycle)</source>
        <translation>lateral (ciclo)</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="195"/>
        <source>θ commanded</source>
        <translation>θ ordenado</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="197"/>
        <source>latest cycle</source>
        <translation>último ciclo</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="197"/>
        <source>cycle means in the window</source>
        <translation>medias de ciclo en la ventana</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="199"/>
        <source>Click to make this the active plot (statistics, export)</source>
        <translation>Clic para hacer de este el gráfico activo (estadísticas, exportación)</translation>
    </message>
</context>
<context>
    <name>finlab::ui::PolarView</name>
    <message>
        <location filename="../ui/plot/polar_view.cpp" line="140"/>
        <source>%1: the plot has no data</source>
        <translation>%1: el gráfico no tiene datos</translation>
    </message>
</context>
<context>
    <name>finlab::ui::ProfileParamsPage</name>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="37"/>
        <source>Parameters</source>
        <translation>Parámetros</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="40"/>
        <source> deg</source>
        <translation> grados</translation>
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
        <translation>A frecuencia fija, la amplitud (y el desplazamiento) siguen senos lentos: los datos para el modelo de mínimos cuadrados de las fuerzas.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="45"/>
        <source>Amplitude: b = 0, a = base + |swing · sin(2π a_mod t)|</source>
        <translation>Amplitud: b = 0, a = base + |excursión · sin(2π a_mod t)|</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="46"/>
        <source>Amplitude and offset: b = b_amp · sin(2π b_mod t), a = base + |(swing − |b|) · sin(2π a_mod t)|</source>
        <translation>Amplitud y desplazamiento: b = b_amp · sin(2π b_mod t), a = base + |(excursión − |b|) · sin(2π a_mod t)|</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="55"/>
        <source>Profile:</source>
        <translation>Perfil:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="56"/>
        <location filename="../ui/wizards/profile_params_page.cpp" line="81"/>
        <source>Frequency f:</source>
        <translation>Frecuencia f:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="56"/>
        <source>Smallest amplitude:</source>
        <translation>Amplitud mínima:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="56"/>
        <source>Amplitude swing:</source>
        <translation>Excursión de la amplitud:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="57"/>
        <source>Amplitude modulation:</source>
        <translation>Modulación de la amplitud:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="57"/>
        <source>Offset amplitude:</source>
        <translation>Amplitud del desplazamiento:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="57"/>
        <source>Offset modulation:</source>
        <translation>Modulación del desplazamiento:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="58"/>
        <source>Duration:</source>
        <translation>Duración:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="79"/>
        <source>Kind:</source>
        <translation>Tipo:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="80"/>
        <source>Before the step:</source>
        <translation>Antes del escalón:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="80"/>
        <source>After the step:</source>
        <translation>Después del escalón:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="80"/>
        <source>Amplitude a:</source>
        <translation>Amplitud a:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="81"/>
        <source>Offset b:</source>
        <translation>Desplazamiento b:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="81"/>
        <source>Seconds before:</source>
        <translation>Segundos antes:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="82"/>
        <source>Seconds after:</source>
        <translation>Segundos después:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="86"/>
        <source>Repeats:</source>
        <translation>Repeticiones:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="101"/>
        <source>Tare first:</source>
        <translation>Tara previa:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="108"/>
        <source>Folder:</source>
        <translation>Carpeta:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="65"/>
        <source>Step the amplitude or the offset at an operating point; each repeat holds the first value, then the second: the data for the FOPDT fits of the force magnitude and angle.</source>
        <translation>Escalón de la amplitud o del desplazamiento en un punto de operación; cada repetición mantiene el primer valor y luego el segundo: los datos para los ajustes FOPDT de la magnitud y el ángulo de la fuerza.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="68"/>
        <source>Amplitude steps (a)</source>
        <translation>Escalones de amplitud (a)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="69"/>
        <source>Offset steps (b)</source>
        <translation>Escalones de desplazamiento (b)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="103"/>
        <source>Browse…</source>
        <translation>Examinar…</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="116"/>
        <source>Run</source>
        <translation>Ejecutar</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="126"/>
        <source>On the command line: finlab %1 --%2</source>
        <translation>En la línea de órdenes: finlab %1 --%2</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="154"/>
        <source>Output folder</source>
        <translation>Carpeta de salida</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="168"/>
        <source>No rig is connected: connect one in the Rig panel first.</source>
        <translation>No hay ningún banco conectado: conecte uno primero en el panel Banco.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="170"/>
        <source>Another experiment is running: wait for it to end or abort it first.</source>
        <translation>Hay otro experimento en marcha: espere a que termine o abórtelo primero.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="201"/>
        <source>Refused: %1</source>
        <translation>Rechazado: %1</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_params_page.cpp" line="204"/>
        <source>Folder: give the output folder.</source>
        <translation>Carpeta: indique la carpeta de salida.</translation>
    </message>
</context>
<context>
    <name>finlab::ui::ProfileResultPage</name>
    <message>
        <location filename="../ui/wizards/profile_result_page.cpp" line="18"/>
        <source>Result</source>
        <translation>Resultado</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_result_page.cpp" line="54"/>
        <source>Cannot read the samples: %1</source>
        <translation>No se pueden leer las muestras: %1</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_result_page.cpp" line="66"/>
        <source>Force magnitude |(forward, lateral)| of the cycle means</source>
        <translation>Magnitud de la fuerza |(avance, lateral)| de las medias por ciclo</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_result_page.cpp" line="67"/>
        <source>magnitude (N)</source>
        <translation>magnitud (N)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_result_page.cpp" line="68"/>
        <location filename="../ui/wizards/profile_result_page.cpp" line="74"/>
        <source>t from the start (s)</source>
        <translation>t desde el inicio (s)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_result_page.cpp" line="68"/>
        <source>N</source>
        <translation>N</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_result_page.cpp" line="69"/>
        <source>Force angle atan2(lateral, forward) and the commanded tail</source>
        <translation>Ángulo de la fuerza atan2(lateral, avance) y la cola comandada</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_result_page.cpp" line="71"/>
        <source>angle (deg)</source>
        <translation>ángulo (grados)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_result_page.cpp" line="72"/>
        <source>a (deg)</source>
        <translation>a (grados)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_result_page.cpp" line="73"/>
        <source>b (deg)</source>
        <translation>b (grados)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_result_page.cpp" line="74"/>
        <source>deg</source>
        <translation>grados</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_result_page.cpp" line="81"/>
        <source>%1 samples in %2.</source>
        <translation>%1 muestras en %2.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_result_page.cpp" line="83"/>
        <source>Fit the first-order-plus-dead-time model with: finlab fit-step --in %1 --input %2 --output magnitude_cycle_N --json model.json</source>
        <translation>Ajuste el modelo de primer orden con tiempo muerto con: finlab fit-step --in %1 --input %2 --output magnitude_cycle_N --json model.json</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_result_page.cpp" line="89"/>
        <source>Step</source>
        <translation>Escalón</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_result_page.cpp" line="89"/>
        <source>At t (s)</source>
        <translation>En t (s)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_result_page.cpp" line="89"/>
        <source>Magnitude before (N)</source>
        <translation>Magnitud antes (N)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_result_page.cpp" line="89"/>
        <source>Magnitude after (N)</source>
        <translation>Magnitud después (N)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_result_page.cpp" line="90"/>
        <source>Angle before (deg)</source>
        <translation>Ángulo antes (grados)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_result_page.cpp" line="90"/>
        <source>Angle after (deg)</source>
        <translation>Ángulo después (grados)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_result_page.cpp" line="104"/>
        <source>Cycle-averaged forward force against a: r = %1.</source>
        <translation>Fuerza de avance promediada por ciclo frente a a: r = %1.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_result_page.cpp" line="106"/>
        <source>Lateral force against b: r = %1.</source>
        <translation>Fuerza lateral frente a b: r = %1.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_result_page.cpp" line="107"/>
        <source>Fit the static models with: finlab fit --in %1/samples.csv</source>
        <translation>Ajuste los modelos estáticos con: finlab fit --in %1/samples.csv</translation>
    </message>
</context>
<context>
    <name>finlab::ui::ProfileRunPage</name>
    <message>
        <location filename="../ui/wizards/profile_run_page.cpp" line="24"/>
        <source>Run</source>
        <translation>Ejecutar</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_run_page.cpp" line="28"/>
        <source>%p %</source>
        <translation>%p %</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_run_page.cpp" line="29"/>
        <source>Abort</source>
        <translation>Abortar</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_run_page.cpp" line="32"/>
        <source>Cycle-averaged force</source>
        <translation>Fuerza promediada por ciclo</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_run_page.cpp" line="34"/>
        <source>forward (N)</source>
        <translation>avance (N)</translation>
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
        <translation>No se puede iniciar: %1</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_run_page.cpp" line="104"/>
        <source>Taring, then %1 s of %2 into %3.</source>
        <translation>Tarando; después %1 s de %2 en %3.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_run_page.cpp" line="106"/>
        <source>step test</source>
        <translation>ensayo de escalón</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_run_page.cpp" line="106"/>
        <source>modulated sweep</source>
        <translation>barrido modulado</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_run_page.cpp" line="162"/>
        <source>The run failed: %1. The tail is centred.</source>
        <translation>La ejecución falló: %1. La cola está centrada.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_run_page.cpp" line="164"/>
        <source>Aborted during the tare; nothing was recorded. The tail is centred.</source>
        <translation>Abortado durante la tara; no se ha registrado nada. La cola está centrada.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_run_page.cpp" line="166"/>
        <source>Aborted; the tail is centred and the %1 samples so far are in %2.</source>
        <translation>Abortado; la cola está centrada y las %1 muestras tomadas están en %2.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_run_page.cpp" line="174"/>
        <source>Recorded %1 samples to %2.</source>
        <translation>%1 muestras grabadas en %2.</translation>
    </message>
</context>
<context>
    <name>finlab::ui::ProfileWizard</name>
    <message>
        <location filename="../ui/wizards/profile_wizard.cpp" line="13"/>
        <source>Step test</source>
        <translation>Ensayo de escalón</translation>
    </message>
    <message>
        <location filename="../ui/wizards/profile_wizard.cpp" line="13"/>
        <source>Modulated sweep</source>
        <translation>Barrido modulado</translation>
    </message>
</context>
<context>
    <name>finlab::ui::RecordingPanel</name>
    <message>
        <location filename="../ui/recording_panel.cpp" line="59"/>
        <source>Folder for recording sessions</source>
        <translation>Carpeta para las sesiones de grabación</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="70"/>
        <location filename="../ui/recording_panel.cpp" line="126"/>
        <source>Open a recording</source>
        <translation>Abrir una grabación</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="71"/>
        <source>CSV files (*.csv);;All files (*)</source>
        <translation>Archivos CSV (*.csv);;Todos los archivos (*)</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="98"/>
        <source>Cannot record: %1</source>
        <translation>No se puede grabar: %1</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="101"/>
        <source>Recording into %1</source>
        <translation>Grabando en %1</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="111"/>
        <source>Recording stopped with an error: %1</source>
        <translation>La grabación se detuvo con un error: %1</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="114"/>
        <source>Recorded %1 samples to %2</source>
        <translation>Grabadas %1 muestras en %2</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="123"/>
        <source>The recording in progress is stopped, with every sample kept; the tail is centred and the rig disconnected.</source>
        <translation>La grabación en curso se detiene, conservando todas las muestras; la cola se centra y el banco se desconecta.</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="125"/>
        <source>The tail is centred and the rig disconnected.</source>
        <translation>La cola se centra y el banco se desconecta.</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="127"/>
        <source>Replaying %1 leaves the live rig. %2</source>
        <translation>Reproducir %1 deja el banco en vivo. %2</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="136"/>
        <source>Cannot open: %1</source>
        <translation>No se puede abrir: %1</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="139"/>
        <source>Replaying %1 (%2 samples)</source>
        <translation>Reproduciendo %1 (%2 muestras)</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="147"/>
        <source>Stop recording</source>
        <translation>Detener grabación</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="147"/>
        <source>Record</source>
        <translation>Grabar</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="153"/>
        <source>Recording: %1 samples in %2</source>
        <translation>Grabando: %1 muestras en %2</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="155"/>
        <source>Replay of %1</source>
        <translation>Reproducción de %1</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="157"/>
        <source>Not recording</source>
        <translation>Sin grabar</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="169"/>
        <source>Sessions folder:</source>
        <translation>Carpeta de sesiones:</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="170"/>
        <source>Each recording gets its own folder in here, named after its start time</source>
        <translation>Cada grabación tiene aquí su propia carpeta, con la hora de inicio como nombre</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="171"/>
        <source>Browse…</source>
        <translation>Examinar…</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="172"/>
        <source>Choose the folder for recording sessions</source>
        <translation>Elegir la carpeta para las sesiones de grabación</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="173"/>
        <source>Notes:</source>
        <translation>Notas:</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="174"/>
        <source>Free text saved as notes.txt next to the samples (editable while recording)</source>
        <translation>Texto libre guardado como notes.txt junto a las muestras (editable durante la grabación)</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="175"/>
        <source>Open recording…</source>
        <translation>Abrir grabación…</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="176"/>
        <source>Open a recorded samples CSV and replay it through the plots (Ctrl+O)</source>
        <translation>Abrir un CSV de muestras grabado y reproducirlo en los gráficos (Ctrl+O)</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="177"/>
        <source>Start or stop recording every sample into a new session folder (Ctrl+R)</source>
        <translation>Empezar o detener la grabación de cada muestra en una nueva carpeta de sesión (Ctrl+R)</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="178"/>
        <source>What is being recorded or replayed</source>
        <translation>Lo que se está grabando o reproduciendo</translation>
    </message>
</context>
<context>
    <name>finlab::ui::RigPanel</name>
    <message>
        <location filename="../ui/rig_panel.cpp" line="118"/>
        <source>Taring: the tail is held still for 2 s</source>
        <translation>Tarando: la cola se mantiene quieta 2 s</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="122"/>
        <source>Tare done</source>
        <translation>Tara hecha</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="122"/>
        <source>Tare failed: %1</source>
        <translation>La tara falló: %1</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="172"/>
        <source>Choose the FT300&apos;s serial port first</source>
        <translation>Elija primero el puerto serie del FT300</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="177"/>
        <source>Cannot connect: %1</source>
        <translation>No se puede conectar: %1</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="180"/>
        <source>Connected: %1</source>
        <translation>Conectado: %1</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="195"/>
        <location filename="../ui/rig_panel.cpp" line="270"/>
        <source>(none)</source>
        <translation>(ninguno)</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="204"/>
        <source>Not connected</source>
        <translation>Sin conexión</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="208"/>
        <source>Stream: %1 frames, %2 frames/s, %3 CRC errors, %4 resyncs, %5 gaps, %6 stalls</source>
        <translation>Flujo: %1 tramas, %2 tramas/s, %3 errores de CRC, %4 resincronizaciones, %5 huecos, %6 pausas</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="231"/>
        <source>Disconnect</source>
        <translation>Desconectar</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="231"/>
        <source>Connect</source>
        <translation>Conectar</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="253"/>
        <source>Rig:</source>
        <translation>Banco:</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="254"/>
        <source>Simulated tank</source>
        <translation>Tanque simulado</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="255"/>
        <source>Hardware (FT300, servo, UR5)</source>
        <translation>Hardware (FT300, servo, UR5)</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="256"/>
        <source>The simulated tank rig, or the hardware on serial ports and the network</source>
        <translation>El banco de tanque simulado, o el hardware en puertos serie y en la red</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="257"/>
        <source>Simulator</source>
        <translation>Simulador</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="258"/>
        <source>Fin:</source>
        <translation>Aleta:</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="259"/>
        <source>The fin design the simulated tank reproduces (the paper&apos;s fin table)</source>
        <translation>El diseño de aleta que reproduce el tanque simulado (la tabla de aletas del artículo)</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="260"/>
        <source>Seed:</source>
        <translation>Semilla:</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="261"/>
        <source>Seed of the simulated sensor noise: the same seed gives the same run</source>
        <translation>Semilla del ruido simulado del sensor: la misma semilla da la misma ejecución</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="262"/>
        <source>Speed:</source>
        <translation>Velocidad:</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="263"/>
        <source>How much faster than real time the simulated rig runs</source>
        <translation>Cuánto más rápido que el tiempo real funciona el banco simulado</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="264"/>
        <source>Hardware</source>
        <translation>Hardware</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="265"/>
        <source>FT300 port:</source>
        <translation>Puerto del FT300:</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="266"/>
        <source>Serial port of the Robotiq FT300 force-torque sensor</source>
        <translation>Puerto serie del sensor de fuerza y momento Robotiq FT300</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="267"/>
        <source>Servo port:</source>
        <translation>Puerto del servo:</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="268"/>
        <source>Serial port of the Arduino driving the tail servo (none: sensor only)</source>
        <translation>Puerto serie del Arduino que mueve el servo de la cola (ninguno: solo sensor)</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="271"/>
        <source>UR5 host:</source>
        <translation>Host del UR5:</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="272"/>
        <source>none</source>
        <translation>ninguno</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="273"/>
        <source>Host name or address of the UR5 arm that tows the rig (empty: no tow)</source>
        <translation>Nombre o dirección del brazo UR5 que remolca el banco (vacío: sin remolque)</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="274"/>
        <source>Open the rig and start acquiring, or centre the tail and close it</source>
        <translation>Abrir el banco y empezar a adquirir, o centrar la cola y cerrarlo</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="275"/>
        <source>Tare</source>
        <translation>Tara</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="276"/>
        <source>Hold the tail still for 2 s and take the mean as the sensor&apos;s zero</source>
        <translation>Mantener la cola quieta 2 s y tomar la media como cero del sensor</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="240"/>
        <source>What the rig reports about itself; written into every recording</source>
        <translation>Lo que el banco informa de sí mismo; se escribe en cada grabación</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="277"/>
        <source>Frames received, rate, frames rejected by their CRC, bytes skipped to find a frame, 10 ms slots with no frame, and pauses the stream recovered from</source>
        <translation>Tramas recibidas, tasa, tramas rechazadas por su CRC, bytes saltados para encontrar una trama, intervalos de 10 ms sin trama y pausas de las que el flujo se recuperó</translation>
    </message>
</context>
<context>
    <name>finlab::ui::RigRunBox</name>
    <message>
        <location filename="../ui/tuning/rig_run_box.cpp" line="72"/>
        <source>A run is already going</source>
        <translation>Ya hay una ejecución en curso</translation>
    </message>
    <message>
        <location filename="../ui/tuning/rig_run_box.cpp" line="76"/>
        <source>Connect a rig first (Rig &gt; Connect)</source>
        <translation>Conecte primero un banco (Banco &gt; Conectar)</translation>
    </message>
    <message>
        <location filename="../ui/tuning/rig_run_box.cpp" line="100"/>
        <source>The %1</source>
        <translation>No se puede: %1</translation>
    </message>
    <message>
        <location filename="../ui/tuning/rig_run_box.cpp" line="123"/>
        <source>Running %1 on %2 for %3 s…</source>
        <translation>Ejecutando %1 sobre %2 durante %3 s…</translation>
    </message>
    <message>
        <location filename="../ui/tuning/rig_run_box.cpp" line="138"/>
        <source>%1: RMSE %2 N, max |error| after the first cycle %3 N</source>
        <translation>%1: RMSE %2 N, |error| máximo tras el primer ciclo %3 N</translation>
    </message>
    <message>
        <location filename="../ui/tuning/rig_run_box.cpp" line="141"/>
        <source>%1 ended early: %2; the tail is centred</source>
        <translation>%1 terminó antes: %2; la cola está centrada</translation>
    </message>
    <message>
        <location filename="../ui/tuning/rig_run_box.cpp" line="155"/>
        <source>Run on the rig</source>
        <translation>Ejecutar en el banco</translation>
    </message>
    <message>
        <location filename="../ui/tuning/rig_run_box.cpp" line="156"/>
        <source>Reference</source>
        <translation>Referencia</translation>
    </message>
    <message>
        <location filename="../ui/tuning/rig_run_box.cpp" line="157"/>
        <source>half-sine:min=N,max=N,period=S | step:to=N[,from=N,at=S] | ramp:from=N,to=N,duration=S[,at=S] | csv:FILE</source>
        <translation>half-sine:min=N,max=N,period=S | step:to=N[,from=N,at=S] | ramp:from=N,to=N,duration=S[,at=S] | csv:ARCHIVO</translation>
    </message>
    <message>
        <location filename="../ui/tuning/rig_run_box.cpp" line="158"/>
        <source>Duration</source>
        <translation>Duración</translation>
    </message>
    <message>
        <location filename="../ui/tuning/rig_run_box.cpp" line="159"/>
        <source>Offset b</source>
        <translation>Desplazamiento b</translation>
    </message>
    <message>
        <location filename="../ui/tuning/rig_run_box.cpp" line="160"/>
        <source>Frequency f</source>
        <translation>Frecuencia f</translation>
    </message>
    <message>
        <location filename="../ui/tuning/rig_run_box.cpp" line="161"/>
        <source>Run on rig</source>
        <translation>Ejecutar en el banco</translation>
    </message>
    <message>
        <location filename="../ui/tuning/rig_run_box.cpp" line="162"/>
        <source>Stop</source>
        <translation>Parar</translation>
    </message>
    <message>
        <location filename="../ui/tuning/rig_run_box.cpp" line="163"/>
        <source>Tracking time on the rig</source>
        <translation>Tiempo de seguimiento en el banco</translation>
    </message>
    <message>
        <location filename="../ui/tuning/rig_run_box.cpp" line="164"/>
        <source>Tail offset held during the run</source>
        <translation>Desplazamiento de la cola mantenido durante la ejecución</translation>
    </message>
    <message>
        <location filename="../ui/tuning/rig_run_box.cpp" line="165"/>
        <source>Flapping frequency held during the run</source>
        <translation>Frecuencia de oscilación mantenida durante la ejecución</translation>
    </message>
    <message>
        <location filename="../ui/tuning/rig_run_box.cpp" line="166"/>
        <source>Track the reference on the connected rig with the controller shown, as finlab track</source>
        <translation>Seguir la referencia en el banco conectado con el controlador mostrado, como finlab track</translation>
    </message>
    <message>
        <location filename="../ui/tuning/rig_run_box.cpp" line="167"/>
        <source>Abort the run; the tail is centred</source>
        <translation>Abortar la ejecución; la cola se centra</translation>
    </message>
</context>
<context>
    <name>finlab::ui::RunComparison</name>
    <message>
        <location filename="../ui/tuning/run_comparison.cpp" line="95"/>
        <source>%1 saved in %2</source>
        <translation>%1 guardada en %2</translation>
    </message>
    <message>
        <location filename="../ui/tuning/run_comparison.cpp" line="97"/>
        <source>%1 is not saved: %2. Use Save run… to write it elsewhere.</source>
        <translation>%1 no está guardada: %2. Use Guardar ejecución… para escribirla en otro lugar.</translation>
    </message>
    <message>
        <location filename="../ui/tuning/run_comparison.cpp" line="153"/>
        <source>%1 (stopped)</source>
        <translation>%1 (detenida)</translation>
    </message>
    <message>
        <location filename="../ui/tuning/run_comparison.cpp" line="154"/>
        <source>Not saved</source>
        <translation>Sin guardar</translation>
    </message>
    <message>
        <location filename="../ui/tuning/run_comparison.cpp" line="155"/>
        <source>Saved in %1</source>
        <translation>Guardada en %1</translation>
    </message>
    <message>
        <location filename="../ui/tuning/run_comparison.cpp" line="158"/>
        <source>On the command line: finlab track --controller %1</source>
        <translation>En la línea de órdenes: finlab track --controller %1</translation>
    </message>
    <message>
        <location filename="../ui/tuning/run_comparison.cpp" line="185"/>
        <source>reference (%1)</source>
        <translation>referencia (%1)</translation>
    </message>
    <message>
        <location filename="../ui/tuning/run_comparison.cpp" line="189"/>
        <source>t (s)</source>
        <translation>t (s)</translation>
    </message>
    <message>
        <location filename="../ui/tuning/run_comparison.cpp" line="189"/>
        <source>forward cycle mean (N)</source>
        <translation>avance medio por ciclo (N)</translation>
    </message>
    <message>
        <location filename="../ui/tuning/run_comparison.cpp" line="213"/>
        <source>There is no run %1</source>
        <translation>No hay ninguna ejecución %1</translation>
    </message>
    <message>
        <location filename="../ui/tuning/run_comparison.cpp" line="233"/>
        <source>Save %1 into a folder</source>
        <translation>Guardar %1 en una carpeta</translation>
    </message>
    <message>
        <location filename="../ui/tuning/run_comparison.cpp" line="253"/>
        <source>%1 holds another session (%2); choose another folder.</source>
        <translation>%1 contiene otra sesión (%2); elija otra carpeta.</translation>
    </message>
    <message>
        <location filename="../ui/tuning/run_comparison.cpp" line="257"/>
        <source>Replace the run?</source>
        <translation>¿Reemplazar la ejecución?</translation>
    </message>
    <message>
        <location filename="../ui/tuning/run_comparison.cpp" line="258"/>
        <source>%1 already holds a tracking run. Replace its track.csv and metrics.json?</source>
        <translation>%1 ya contiene una ejecución de seguimiento. ¿Reemplazar su track.csv y su metrics.json?</translation>
    </message>
    <message>
        <location filename="../ui/tuning/run_comparison.cpp" line="264"/>
        <source>Saved %1 to %2</source>
        <translation>%1 guardada en %2</translation>
    </message>
    <message>
        <location filename="../ui/tuning/run_comparison.cpp" line="286"/>
        <source>Run</source>
        <translation>Ensayo</translation>
    </message>
    <message>
        <location filename="../ui/tuning/run_comparison.cpp" line="286"/>
        <source>Controller</source>
        <translation>Controlador</translation>
    </message>
    <message>
        <location filename="../ui/tuning/run_comparison.cpp" line="286"/>
        <source>Reference</source>
        <translation>Referencia</translation>
    </message>
    <message>
        <location filename="../ui/tuning/run_comparison.cpp" line="287"/>
        <source>Max |e| after 1st cycle (N)</source>
        <translation>|e| máx. tras el 1.er ciclo (N)</translation>
    </message>
    <message>
        <location filename="../ui/tuning/run_comparison.cpp" line="288"/>
        <source>RMSE after 1st cycle (N)</source>
        <translation>RMSE tras el 1.er ciclo (N)</translation>
    </message>
    <message>
        <location filename="../ui/tuning/run_comparison.cpp" line="288"/>
        <source>Saturated (s)</source>
        <translation>Saturado (s)</translation>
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
        <translation>Quitar ejecución</translation>
    </message>
    <message>
        <location filename="../ui/tuning/run_comparison.cpp" line="290"/>
        <source>Remove the selected run from the comparison; its session folder stays</source>
        <translation>Quitar de la comparación la ejecución seleccionada; su carpeta de sesión se conserva</translation>
    </message>
    <message>
        <location filename="../ui/tuning/run_comparison.cpp" line="291"/>
        <source>Save run…</source>
        <translation>Guardar ejecución…</translation>
    </message>
    <message>
        <location filename="../ui/tuning/run_comparison.cpp" line="292"/>
        <source>Write the selected run into a folder as finlab track --out does (track.csv, metrics.json); the Sessions browser and finlab report open it</source>
        <translation>Escribe la ejecución seleccionada en una carpeta como lo hace finlab track --out (track.csv, metrics.json); el explorador de sesiones y finlab report la abren</translation>
    </message>
    <message>
        <location filename="../ui/tuning/run_comparison.cpp" line="294"/>
        <source>The reference and the measured cycle-mean forward force of every ticked run</source>
        <translation>La referencia y la fuerza de avance media por ciclo medida de cada ejecución marcada</translation>
    </message>
    <message>
        <location filename="../ui/tuning/run_comparison.cpp" line="295"/>
        <source>Runs on the rig: reference and measured force</source>
        <translation>Ejecuciones en el banco: referencia y fuerza medida</translation>
    </message>
</context>
<context>
    <name>finlab::ui::SessionStatusBar</name>
    <message>
        <location filename="../ui/session_status_bar.cpp" line="31"/>
        <source>Simulated rig</source>
        <translation>Banco simulado</translation>
    </message>
    <message>
        <location filename="../ui/session_status_bar.cpp" line="31"/>
        <source>Hardware rig: %1</source>
        <translation>Banco de hardware: %1</translation>
    </message>
    <message>
        <location filename="../ui/session_status_bar.cpp" line="32"/>
        <source>No rig</source>
        <translation>Sin banco</translation>
    </message>
    <message>
        <location filename="../ui/session_status_bar.cpp" line="32"/>
        <source>Replay</source>
        <translation>Reproducción</translation>
    </message>
    <message>
        <location filename="../ui/session_status_bar.cpp" line="33"/>
        <source>connected</source>
        <translation>conectado</translation>
    </message>
    <message>
        <location filename="../ui/session_status_bar.cpp" line="33"/>
        <source>disconnected</source>
        <translation>desconectado</translation>
    </message>
    <message>
        <location filename="../ui/session_status_bar.cpp" line="35"/>
        <source>%1 samples/s</source>
        <translation>%1 muestras/s</translation>
    </message>
    <message>
        <location filename="../ui/session_status_bar.cpp" line="44"/>
        <source>Frames lost (10 ms slots with no frame), frames rejected by their CRC, pauses the stream recovered from, and the times the sensor was lost and how long it was away in all</source>
        <translation>Tramas perdidas (intervalos de 10 ms sin trama), tramas rechazadas por su CRC, pausas de las que el flujo se recuperó, y las veces que se perdió el sensor y cuánto tiempo estuvo ausente en total</translation>
    </message>
    <message>
        <location filename="../ui/session_status_bar.cpp" line="52"/>
        <source>frames lost %1 · CRC errors %2 · stalls %3</source>
        <translation>tramas perdidas %1 · errores de CRC %2 · pausas %3</translation>
    </message>
    <message>
        <location filename="../ui/session_status_bar.cpp" line="54"/>
        <source> · sensor lost %1× for %2 s</source>
        <translation> · sensor perdido %1× durante %2 s</translation>
    </message>
    <message>
        <location filename="../ui/session_status_bar.cpp" line="37"/>
        <source>● recording (%1 samples)</source>
        <translation>● grabando (%1 muestras)</translation>
    </message>
    <message>
        <location filename="../ui/session_status_bar.cpp" line="37"/>
        <source>not recording</source>
        <translation>sin grabar</translation>
    </message>
    <message>
        <location filename="../ui/session_status_bar.cpp" line="40"/>
        <source>elapsed %1:%2:%3</source>
        <translation>transcurrido %1:%2:%3</translation>
    </message>
    <message>
        <location filename="../ui/session_status_bar.cpp" line="41"/>
        <source>The rig in use</source>
        <translation>El banco en uso</translation>
    </message>
    <message>
        <location filename="../ui/session_status_bar.cpp" line="42"/>
        <source>Whether the rig is open and streaming</source>
        <translation>Si el banco está abierto y transmitiendo</translation>
    </message>
    <message>
        <location filename="../ui/session_status_bar.cpp" line="43"/>
        <source>Samples received per second (real time)</source>
        <translation>Muestras recibidas por segundo (tiempo real)</translation>
    </message>
    <message>
        <location filename="../ui/session_status_bar.cpp" line="46"/>
        <source>Recording state</source>
        <translation>Estado de la grabación</translation>
    </message>
    <message>
        <location filename="../ui/session_status_bar.cpp" line="47"/>
        <source>Time since the recording started, or since connecting</source>
        <translation>Tiempo desde que empezó la grabación, o desde la conexión</translation>
    </message>
</context>
<context>
    <name>finlab::ui::SessionsBrowser</name>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="129"/>
        <source>Skipped: %1</source>
        <translation>Omitido: %1</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="136"/>
        <source>recording</source>
        <translation>grabación</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="137"/>
        <source>sweep</source>
        <translation>barrido</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="138"/>
        <source>step test</source>
        <translation>prueba de escalón</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="139"/>
        <source>modulated sweep</source>
        <translation>barrido modulado</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="140"/>
        <source>tracking run</source>
        <translation>seguimiento</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="148"/>
        <source>%1 of %2 tests</source>
        <translation>%1 de %2 pruebas</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="148"/>
        <source>%1 tests done</source>
        <translation>%1 pruebas hechas</translation>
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
        <translation>completa</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="168"/>
        <source>interrupted</source>
        <translation>interrumpida</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="259"/>
        <location filename="../ui/sessions/sessions_browser.cpp" line="324"/>
        <source>Notes</source>
        <translation>Notas</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="265"/>
        <source>Notes saved in %1</source>
        <translation>Notas guardadas en %1</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="272"/>
        <source>no session selected</source>
        <translation>ninguna sesión seleccionada</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="287"/>
        <source>Save the session&apos;s report</source>
        <translation>Guardar el informe de la sesión</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="287"/>
        <source>PDF (*.pdf)</source>
        <translation>PDF (*.pdf)</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="293"/>
        <source>Report written to %1 (pages: %2)</source>
        <translation>Informe escrito en %1 (páginas: %2)</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="295"/>
        <source>Report</source>
        <translation>Informe</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="300"/>
        <source>Add a sessions folder</source>
        <translation>Añadir una carpeta de sesiones</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="321"/>
        <source>No sessions folder: choose one in the Recording panel or add one.</source>
        <translation>Sin carpeta de sesiones: elija una en el panel Grabación o añada una.</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="322"/>
        <source>Sessions in: %1</source>
        <translation>Sesiones en: %1</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="324"/>
        <source>Date/time</source>
        <translation>Fecha/hora</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="324"/>
        <source>Kind</source>
        <translation>Tipo</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="324"/>
        <source>Fin</source>
        <translation>Aleta</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="324"/>
        <source>Rig</source>
        <translation>Banco</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="324"/>
        <source>Tests / duration</source>
        <translation>Pruebas / duración</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="324"/>
        <source>Status</source>
        <translation>Estado</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="324"/>
        <source>Folder</source>
        <translation>Carpeta</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="325"/>
        <source>Add folder…</source>
        <translation>Añadir carpeta…</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="326"/>
        <source>List the sessions of another folder too</source>
        <translation>Listar también las sesiones de otra carpeta</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="327"/>
        <source>Refresh</source>
        <translation>Actualizar</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="328"/>
        <source>Read the sessions folders again</source>
        <translation>Volver a leer las carpetas de sesiones</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="329"/>
        <source>Free text saved as notes.txt in the session&apos;s folder</source>
        <translation>Texto libre guardado como notes.txt en la carpeta de la sesión</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="330"/>
        <source>Open</source>
        <translation>Abrir</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="331"/>
        <source>Show the session&apos;s samples in the main plots (double-click does the same)</source>
        <translation>Mostrar las muestras de la sesión en los gráficos principales (doble clic hace lo mismo)</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="332"/>
        <source>Models…</source>
        <translation>Modelos…</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="333"/>
        <source>Fit and view the models of this session</source>
        <translation>Ajustar y ver los modelos de esta sesión</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="334"/>
        <source>Report…</source>
        <translation>Informe…</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="335"/>
        <source>Write a PDF report of the session: metadata, notes, plots and tables</source>
        <translation>Escribir un informe PDF de la sesión: metadatos, notas, gráficos y tablas</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="336"/>
        <source>Compare fins</source>
        <translation>Comparar aletas</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="337"/>
        <source>Put the selected sweeps side by side in the fin table</source>
        <translation>Poner los barridos seleccionados uno junto a otro en la tabla de aletas</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="338"/>
        <source>Notes of the selected session:</source>
        <translation>Notas de la sesión seleccionada:</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="339"/>
        <source>Save notes</source>
        <translation>Guardar notas</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_browser.cpp" line="340"/>
        <source>Write the notes into the session&apos;s notes.txt</source>
        <translation>Escribir las notas en el notes.txt de la sesión</translation>
    </message>
</context>
<context>
    <name>finlab::ui::SessionsWindow</name>
    <message>
        <location filename="../ui/sessions/sessions_window.cpp" line="61"/>
        <location filename="../ui/sessions/sessions_window.cpp" line="79"/>
        <source>Fin comparison</source>
        <translation>Comparación de aletas</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_window.cpp" line="77"/>
        <source>FinLab — Sessions</source>
        <translation>FinLab — Sesiones</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_window.cpp" line="78"/>
        <source>Sessions</source>
        <translation>Sesiones</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_window.cpp" line="81"/>
        <source>Show more tabs</source>
        <translation>Mostrar más pestañas</translation>
    </message>
</context>
<context>
    <name>finlab::ui::StaticModelPage</name>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="109"/>
        <source>Saved %1</source>
        <translation>Guardado %1</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="129"/>
        <source>%1: no results.csv or samples.csv to fit</source>
        <translation>%1: no hay results.csv ni samples.csv que ajustar</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="177"/>
        <source>Tick at least one basket to fit</source>
        <translation>Marque al menos una cesta para ajustar</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="190"/>
        <source>%1 on %2 rows of %3</source>
        <translation>%1 sobre %2 filas de %3</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="192"/>
        <source> (%1 of %2 skipped: an empty cell)</source>
        <translation> (%1 de %2 omitidas: una celda vacía)</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="194"/>
        <source>MAE in percent of the target&apos;s range; CV: %1 contiguous folds. Lowest cross-validated MAE: %2; recommended: %3 (the smallest basket within one standard error of the lowest).</source>
        <translation>MAE en porcentaje del rango del objetivo; VC: %1 bloques contiguos. Menor MAE de validación cruzada: %2; recomendada: %3 (la cesta más pequeña a menos de un error estándar de la menor).</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="213"/>
        <source>★ recommended</source>
        <translation>★ recomendada</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="213"/>
        <source>lowest CV MAE</source>
        <translation>menor MAE de VC</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="252"/>
        <source>data</source>
        <translation>datos</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="252"/>
        <source>model %1</source>
        <translation>modelo %1</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="253"/>
        <source>residual</source>
        <translation>residuo</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="254"/>
        <source>t (s)</source>
        <translation>t (s)</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="254"/>
        <source>row</source>
        <translation>fila</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="256"/>
        <source>residual (N)</source>
        <translation>residuo (N)</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="257"/>
        <source>%1: data and model %2</source>
        <translation>%1: datos y modelo %2</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="258"/>
        <source>Residuals of %1</source>
        <translation>Residuos de %1</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="273"/>
        <source>Fit the baskets first</source>
        <translation>Ajuste primero las cestas</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="300"/>
        <source>Data</source>
        <translation>Datos</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="301"/>
        <source>Baskets</source>
        <translation>Cestas</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="302"/>
        <source>CV folds</source>
        <translation>Bloques de VC</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="303"/>
        <source>Fit baskets</source>
        <translation>Ajustar cestas</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="304"/>
        <source>Save model</source>
        <translation>Guardar modelo</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="305"/>
        <source>The session&apos;s CSV to fit: results.csv holds one row per held regime, samples.csv every sample</source>
        <translation>El CSV de la sesión que se ajusta: results.csv tiene una fila por régimen mantenido, samples.csv todas las muestras</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="306"/>
        <source>The paper&apos;s baskets of regressor terms to compare; each adds two terms to the previous one</source>
        <translation>Las cestas de términos regresores del artículo que se comparan; cada una añade dos términos a la anterior</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="307"/>
        <source>Contiguous blocks of rows held out in turn for the cross-validated MAE</source>
        <translation>Bloques contiguos de filas que se reservan por turnos para el MAE de validación cruzada</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="308"/>
        <source>Fit the ticked baskets and compare them, as finlab fit --compare</source>
        <translation>Ajustar las cestas marcadas y compararlas, como finlab fit --compare</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="309"/>
        <source>The target column and the selected basket&apos;s model on the same rows</source>
        <translation>La columna objetivo y el modelo de la cesta elegida sobre las mismas filas</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="310"/>
        <source>Data minus model for the selected basket</source>
        <translation>Datos menos modelo para la cesta elegida</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="311"/>
        <source>Writes the comparison JSON (as finlab fit --compare --json) into the session folder</source>
        <translation>Escribe el JSON de la comparación (como finlab fit --compare --json) en la carpeta de la sesión</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="313"/>
        <source>Scaled</source>
        <translation>Escalado</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="312"/>
        <source>MAE %</source>
        <translation>MAE %</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="312"/>
        <source>CV MAE %</source>
        <translation>MAE VC %</translation>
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
        <translation>Cesta</translation>
    </message>
    <message>
        <location filename="../ui/models/static_model_page.cpp" line="312"/>
        <source>Rank</source>
        <translation>Rango</translation>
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
        <translation>La vista polar no tiene cursores; elija un gráfico temporal para las estadísticas</translation>
    </message>
    <message>
        <location filename="../ui/stats_panel.cpp" line="74"/>
        <source>Cursor 1: %1 s · cursor 2: %2 s · Δt = %3 s</source>
        <translation>Cursor 1: %1 s · cursor 2: %2 s · Δt = %3 s</translation>
    </message>
    <message>
        <location filename="../ui/stats_panel.cpp" line="76"/>
        <source>Click a plot for cursor 1, shift+click for cursor 2</source>
        <translation>Clic en un gráfico para el cursor 1, mayús+clic para el cursor 2</translation>
    </message>
    <message>
        <location filename="../ui/stats_panel.cpp" line="90"/>
        <source>Series</source>
        <translation>Serie</translation>
    </message>
    <message>
        <location filename="../ui/stats_panel.cpp" line="90"/>
        <source>Mean</source>
        <translation>Media</translation>
    </message>
    <message>
        <location filename="../ui/stats_panel.cpp" line="90"/>
        <source>SD</source>
        <translation>DE</translation>
    </message>
    <message>
        <location filename="../ui/stats_panel.cpp" line="90"/>
        <source>Min</source>
        <translation>Mín</translation>
    </message>
    <message>
        <location filename="../ui/stats_panel.cpp" line="90"/>
        <source>Max</source>
        <translation>Máx</translation>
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
        <translation>Estadísticas de los datos visibles en el gráfico activo y los valores en los cursores</translation>
    </message>
    <message>
        <location filename="../ui/stats_panel.cpp" line="93"/>
        <source>Time between the two cursors</source>
        <translation>Tiempo entre los dos cursores</translation>
    </message>
    <message>
        <location filename="../ui/stats_panel.cpp" line="94"/>
        <source>The active plot</source>
        <translation>El gráfico activo</translation>
    </message>
</context>
<context>
    <name>finlab::ui::StepModelPage</name>
    <message>
        <location filename="../ui/models/step_model_page.cpp" line="110"/>
        <source>Saved %1</source>
        <translation>Guardado %1</translation>
    </message>
    <message>
        <location filename="../ui/models/step_model_page.cpp" line="130"/>
        <source>%1: no samples.csv with a step test</source>
        <translation>%1: no hay samples.csv con un ensayo de escalón</translation>
    </message>
    <message>
        <location filename="../ui/models/step_model_page.cpp" line="163"/>
        <source> N/deg</source>
        <translation> N/grado</translation>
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
        <translation>Escalones: %1, filas: %8; ajuste %2 %. Inicio de dos puntos: K %3, τ %4 s, L %5 s. Residuos: RMSE %6, autocorrelación de retardo 1 %7.</translation>
    </message>
    <message>
        <location filename="../ui/models/step_model_page.cpp" line="175"/>
        <source>The residuals are correlated: the standard errors assume white residuals and are optimistic.</source>
        <translation>Los residuos están correlacionados: los errores estándar suponen residuos blancos y son optimistas.</translation>
    </message>
    <message>
        <location filename="../ui/models/step_model_page.cpp" line="180"/>
        <source>measured %1</source>
        <translation>%1 medida</translation>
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
        <translation>fuerza (N)</translation>
    </message>
    <message>
        <location filename="../ui/models/step_model_page.cpp" line="183"/>
        <source>input (deg)</source>
        <translation>entrada (grados)</translation>
    </message>
    <message>
        <location filename="../ui/models/step_model_page.cpp" line="184"/>
        <source>Step response and fitted FOPDT</source>
        <translation>Respuesta al escalón y FOPDT ajustado</translation>
    </message>
    <message>
        <location filename="../ui/models/step_model_page.cpp" line="185"/>
        <location filename="../ui/models/step_model_page.cpp" line="227"/>
        <source>Stepped input</source>
        <translation>Entrada en escalón</translation>
    </message>
    <message>
        <location filename="../ui/models/step_model_page.cpp" line="200"/>
        <source>Fit the step response first</source>
        <translation>Ajuste primero la respuesta al escalón</translation>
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
        <translation>Ajustar FOPDT</translation>
    </message>
    <message>
        <location filename="../ui/models/step_model_page.cpp" line="232"/>
        <source>Save model</source>
        <translation>Guardar modelo</translation>
    </message>
    <message>
        <location filename="../ui/models/step_model_page.cpp" line="233"/>
        <source>Writes the model JSON (as finlab fit-step --json) into the session folder</source>
        <translation>Escribe el JSON del modelo (como finlab fit-step --json) en la carpeta de la sesión</translation>
    </message>
    <message>
        <location filename="../ui/models/step_model_page.cpp" line="234"/>
        <source>Tune this model…</source>
        <translation>Ajustar un controlador con este modelo…</translation>
    </message>
    <message>
        <location filename="../ui/models/step_model_page.cpp" line="235"/>
        <source>The stepped column: a_deg for amplitude steps, b_deg for offset steps</source>
        <translation>La columna en escalón: a_deg para escalones de amplitud, b_deg para escalones de desplazamiento</translation>
    </message>
    <message>
        <location filename="../ui/models/step_model_page.cpp" line="236"/>
        <source>Fit K, τ and L to the steps, as finlab fit-step</source>
        <translation>Ajustar K, τ y L a los escalones, como finlab fit-step</translation>
    </message>
    <message>
        <location filename="../ui/models/step_model_page.cpp" line="237"/>
        <source>Open the controller tuning panel on this model</source>
        <translation>Abrir el panel de ajuste del controlador con este modelo</translation>
    </message>
    <message>
        <location filename="../ui/models/step_model_page.cpp" line="238"/>
        <source>The measured cycle-mean force and the fitted FOPDT&apos;s response</source>
        <translation>La fuerza media por ciclo medida y la respuesta del FOPDT ajustado</translation>
    </message>
    <message>
        <location filename="../ui/models/step_model_page.cpp" line="239"/>
        <source>The stepped input</source>
        <translation>La entrada en escalón</translation>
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
        <translation>Elija un plan incorporado o fije los rangos; los límites del banco excluyen los puntos que prohíben.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="41"/>
        <source>Custom</source>
        <translation>Personalizado</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="45"/>
        <source>Grid: every allowed point</source>
        <translation>Rejilla: todos los puntos permitidos</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="46"/>
        <source>Adaptive: coarse scan, then refine</source>
        <translation>Adaptativo: barrido grueso y luego refinamiento</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="48"/>
        <source>Serpentine</source>
        <translation>Serpentina</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="49"/>
        <source>Raster</source>
        <translation>Por filas</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="51"/>
        <source>Ranges</source>
        <translation>Rangos</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="53"/>
        <source>from</source>
        <translation>desde</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="53"/>
        <source>to</source>
        <translation>hasta</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="53"/>
        <source>step</source>
        <translation>paso</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="56"/>
        <source>Amplitude a</source>
        <translation>Amplitud a</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="56"/>
        <source>Offset b</source>
        <translation>Desplazamiento b</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="56"/>
        <source>Frequency f</source>
        <translation>Frecuencia f</translation>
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
        <translation> grados</translation>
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
        <translation>Cada ensayo</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="74"/>
        <source>Measured cycles:</source>
        <translation>Ciclos medidos:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="75"/>
        <source>Settling cycles:</source>
        <translation>Ciclos de asentamiento:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="76"/>
        <source>Settle at least:</source>
        <translation>Asentar al menos:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="77"/>
        <source>Order:</source>
        <translation>Orden:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="81"/>
        <source> deg·Hz</source>
        <translation> grados·Hz</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="83"/>
        <source>Limits (the plan may be stricter than the rig, never looser)</source>
        <translation>Límites (el plan puede ser más estricto que el banco, nunca más laxo)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="85"/>
        <source>|b| at most:</source>
        <translation>|b| como máximo:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="86"/>
        <source>a + |b| at most:</source>
        <translation>a + |b| como máximo:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="87"/>
        <source>a · f at most:</source>
        <translation>a · f como máximo:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="88"/>
        <source>f at most:</source>
        <translation>f como máximo:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="92"/>
        <source>Adaptive design</source>
        <translation>Diseño adaptativo</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="94"/>
        <source>Coarse frequency step:</source>
        <translation>Paso grueso de frecuencia:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="95"/>
        <source>Refine around the best f by ±:</source>
        <translation>Refinar alrededor de la mejor f en ±:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="98"/>
        <source>Write every sample (samples.csv)</source>
        <translation>Escribir todas las muestras (samples.csv)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="101"/>
        <source>Browse…</source>
        <translation>Examinar…</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="106"/>
        <source>Session</source>
        <translation>Sesión</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="108"/>
        <source>Folder:</source>
        <translation>Carpeta:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="109"/>
        <source>Tare before the first test:</source>
        <translation>Tara antes del primer ensayo:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="117"/>
        <source>Preset:</source>
        <translation>Plan predefinido:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="118"/>
        <source>Strategy:</source>
        <translation>Estrategia:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="191"/>
        <source>Resuming the session in %1 (tests done: %2). The plan is the session&apos;s own.</source>
        <translation>Reanudando la sesión en %1 (ensayos hechos: %2). El plan es el de la sesión.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="217"/>
        <source>The preset %1 does not fit this rig: %2</source>
        <translation>El plan predefinido %1 no cabe en este banco: %2</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="226"/>
        <source>Session folder</source>
        <translation>Carpeta de la sesión</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="263"/>
        <source>No rig is connected: connect one in the Rig panel first.</source>
        <translation>No hay ningún banco conectado: conecte uno primero en el panel Banco.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="265"/>
        <source>Another experiment is running: wait for it to end or abort it first.</source>
        <translation>Hay otro experimento en marcha: espere a que termine o abórtelo primero.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="271"/>
        <source>The plan is refused: %1</source>
        <translation>El plan se rechaza: %1</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_plan_page.cpp" line="274"/>
        <source>Folder: give the session folder.</source>
        <translation>Carpeta: indique la carpeta de la sesión.</translation>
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
        <translation>Vista previa</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_preview_page.cpp" line="27"/>
        <source>The tests the plan asks for, over the a–f plane for each offset b.</source>
        <translation>Los ensayos que pide el plan, sobre el plano a–f para cada desplazamiento b.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_preview_page.cpp" line="38"/>
        <source>Run</source>
        <translation>Ejecutar</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_preview_page.cpp" line="50"/>
        <source>&lt;b&gt;%1&lt;/b&gt; (adaptive): at most &lt;b&gt;%2&lt;/b&gt; tests, %3 known now and up to %4 chosen from the results.</source>
        <translation>&lt;b&gt;%1&lt;/b&gt; (adaptativo): como máximo &lt;b&gt;%2&lt;/b&gt; ensayos, %3 conocidos ahora y hasta %4 elegidos a partir de los resultados.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_preview_page.cpp" line="52"/>
        <source>&lt;b&gt;%1&lt;/b&gt; (grid): &lt;b&gt;%2&lt;/b&gt; tests.</source>
        <translation>&lt;b&gt;%1&lt;/b&gt; (rejilla): &lt;b&gt;%2&lt;/b&gt; ensayos.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_preview_page.cpp" line="54"/>
        <source>%1 already done in the session.</source>
        <translation>%1 ya hechos en la sesión.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_preview_page.cpp" line="56"/>
        <source>Estimated tank time: &lt;b&gt;%1&lt;/b&gt; (%2 measured cycles, at least %3 settling cycles or %4 s per test).</source>
        <translation>Tiempo de tanque estimado: &lt;b&gt;%1&lt;/b&gt; (%2 ciclos medidos, al menos %3 ciclos de asentamiento o %4 s por ensayo).</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_preview_page.cpp" line="61"/>
        <source>Session folder: %1</source>
        <translation>Carpeta de la sesión: %1</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_preview_page.cpp" line="82"/>
        <source>b = %1 deg</source>
        <translation>b = %1 grados</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_preview_page.cpp" line="83"/>
        <source>f (Hz)</source>
        <translation>f (Hz)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_preview_page.cpp" line="83"/>
        <source>a (deg)</source>
        <translation>a (grados)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_preview_page.cpp" line="85"/>
        <source>planned (%1)</source>
        <translation>planificados (%1)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_preview_page.cpp" line="85"/>
        <source>done (%1)</source>
        <translation>hechos (%1)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_preview_page.cpp" line="87"/>
        <source>b = %1°</source>
        <translation>b = %1°</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_preview_page.cpp" line="90"/>
        <source>The adaptive design chooses its later tests from the results; only the known ones are drawn.</source>
        <translation>El diseño adaptativo elige sus ensayos posteriores a partir de los resultados; solo se dibujan los conocidos.</translation>
    </message>
</context>
<context>
    <name>finlab::ui::SweepResultsPage</name>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="26"/>
        <source>Results</source>
        <translation>Resultados</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="38"/>
        <source>Export results CSV…</source>
        <translation>Exportar resultados CSV…</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="39"/>
        <source>Export heatmaps…</source>
        <translation>Exportar mapas de calor…</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="45"/>
        <source>Offset b:</source>
        <translation>Desplazamiento b:</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="71"/>
        <source>&lt;b&gt;%1 tests&lt;/b&gt;, tank time %2. &lt;b&gt;Best regime&lt;/b&gt; (★): a = %3 deg, b = %4 deg, f = %5 Hz, forward %6 N. Negative forward force in %7 % of the tests.</source>
        <translation>&lt;b&gt;%1 ensayos&lt;/b&gt;, tiempo de tanque %2. &lt;b&gt;Mejor régimen&lt;/b&gt; (★): a = %3 grados, b = %4 grados, f = %5 Hz, avance %6 N. Fuerza de avance negativa en el %7 % de los ensayos.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="82"/>
        <source>not tested</source>
        <translation>no ensayado</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="83"/>
        <source>yes (r = %1)</source>
        <translation>sí (r = %1)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="84"/>
        <source>no (r = %1)</source>
        <translation>no (r = %1)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="86"/>
        <source>&lt;b&gt;Controllable&lt;/b&gt; (dashed outline): f = %1 Hz (band %2–%3 Hz), a from %4 to %5 deg, slope %6 N/deg; side force follows b: %7.</source>
        <translation>&lt;b&gt;Controlable&lt;/b&gt; (contorno discontinuo): f = %1 Hz (banda %2–%3 Hz), a de %4 a %5 grados, pendiente %6 N/grado; la fuerza lateral sigue a b: %7.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="91"/>
        <source>&lt;b&gt;Controllable&lt;/b&gt;: no frequency qualifies.</source>
        <translation>&lt;b&gt;Controlable&lt;/b&gt;: ninguna frecuencia cumple.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="100"/>
        <source>%1 deg</source>
        <translation>%1 grados</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="113"/>
        <source>Column &quot;%1&quot; of results.csv</source>
        <translation>Columna «%1» de results.csv</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="152"/>
        <source>Test</source>
        <translation>Ensayo</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="152"/>
        <source>b (deg)</source>
        <translation>b (grados)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="153"/>
        <source>Forward (N)</source>
        <translation>Avance (N)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="153"/>
        <source>Side (N)</source>
        <translation>Lateral (N)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="153"/>
        <source>Forward SD (N)</source>
        <translation>Desv. típ. avance (N)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="153"/>
        <source>Side SD (N)</source>
        <translation>Desv. típ. lateral (N)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="154"/>
        <source>Magnitude (N)</source>
        <translation>Magnitud (N)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="154"/>
        <source>Angle (deg)</source>
        <translation>Ángulo (grados)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="154"/>
        <source>Cycles</source>
        <translation>Ciclos</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="154"/>
        <source>Samples</source>
        <translation>Muestras</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="169"/>
        <source>Mean forward force, b = %1 deg</source>
        <translation>Fuerza de avance media, b = %1 grados</translation>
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
        <translation>a (grados)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="169"/>
        <source>forward (N)</source>
        <translation>avance (N)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="170"/>
        <source>Mean side force, b = %1 deg</source>
        <translation>Fuerza lateral media, b = %1 grados</translation>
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
        <translation>Exportar resultados CSV</translation>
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
        <translation>Exportar mapas de calor</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_results_page.cpp" line="226"/>
        <source>Images (*.png *.svg)</source>
        <translation>Imágenes (*.png *.svg)</translation>
    </message>
</context>
<context>
    <name>finlab::ui::SweepRunPage</name>
    <message>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="25"/>
        <source>Run</source>
        <translation>Ejecutar</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="26"/>
        <source>Each test settles, then its forward and side force are averaged over whole cycles and journalled.</source>
        <translation>Cada ensayo se asienta; luego su fuerza de avance y lateral se promedian sobre ciclos completos y se registran en el diario.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="31"/>
        <source>%v of %m tests</source>
        <translation>%v de %m ensayos</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="32"/>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="125"/>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="185"/>
        <source>Pause</source>
        <translation>Pausa</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="33"/>
        <source>Abort</source>
        <translation>Abortar</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="36"/>
        <source>Forward force of the test in progress</source>
        <translation>Fuerza de avance del ensayo en curso</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="38"/>
        <source>forward (N)</source>
        <translation>avance (N)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="39"/>
        <source>cycle mean (N)</source>
        <translation>media del ciclo (N)</translation>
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
        <translation>No se puede iniciar: %1</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="127"/>
        <source>Taring and starting in %1…</source>
        <translation>Tarando e iniciando en %1…</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="139"/>
        <source>%1 of %2 tests; tank time %3, about %4 left.</source>
        <translation>%1 de %2 ensayos; tiempo de tanque %3, quedan unos %4.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="145"/>
        <source>Last: a %1, b %2, f %3 → forward %4 N, lateral %5 N.</source>
        <translation>Último: a %1, b %2, f %3 → avance %4 N, lateral %5 N.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="153"/>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="189"/>
        <source>Paused: the tail is centred.</source>
        <translation>En pausa: la cola está centrada.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="171"/>
        <source>Commanded now: nothing; the rig stopped the tail and it stays centred until the device is back.</source>
        <translation>Comandado ahora: nada; el banco detuvo la cola y sigue centrada hasta que vuelva el dispositivo.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="173"/>
        <source>Commanded now: a = %1 deg, b = %2 deg, f = %3 Hz</source>
        <translation>Comandado ahora: a = %1 grados, b = %2 grados, f = %3 Hz</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="188"/>
        <source>Resume</source>
        <translation>Reanudar</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="211"/>
        <source>The sweep failed: %1. The tail is centred; %2 tests are kept in %3.</source>
        <translation>El barrido falló: %1. La cola está centrada; se conservan %2 ensayos en %3.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="214"/>
        <source>Interrupted after %1 tests; the tail is centred. Continue with Experiments &gt; Resume a session… or: finlab sweep --out %2 --resume</source>
        <translation>Interrumpido tras %1 ensayos; la cola está centrada. Continúe con Experimentos &gt; Reanudar una sesión… o: finlab sweep --out %2 --resume</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_run_page.cpp" line="221"/>
        <source>Completed: %1 tests in %2.</source>
        <translation>Completado: %1 ensayos en %2.</translation>
    </message>
</context>
<context>
    <name>finlab::ui::SweepWizard</name>
    <message>
        <location filename="../ui/wizards/sweep_wizard.cpp" line="23"/>
        <source>Sweep</source>
        <translation>Barrido</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_wizard.cpp" line="43"/>
        <source>Connect the rig the session was recorded on first.</source>
        <translation>Conecte primero el banco en el que se grabó la sesión.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_wizard.cpp" line="76"/>
        <source>%1/metadata.json: the session was started with %2 = %3, the connected rig has %4; connect the same rig to resume it.</source>
        <translation>%1/metadata.json: la sesión se inició con %2 = %3, el banco conectado tiene %4; conecte el mismo banco para reanudarla.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_wizard.cpp" line="96"/>
        <source>%1: not a sweep session (no metadata.json)</source>
        <translation>%1: no es una sesión de barrido (no hay metadata.json)</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_wizard.cpp" line="62"/>
        <source>The sweep in %1 is complete (%2 tests): nothing is left to resume.</source>
        <translation>El barrido en %1 está completo (%2 ensayos): no queda nada por reanudar.</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_wizard.cpp" line="106"/>
        <source>%1: plan: %2</source>
        <translation>%1: plan: %2</translation>
    </message>
    <message>
        <location filename="../ui/wizards/sweep_wizard.cpp" line="113"/>
        <source>%1: the session has no completed test yet</source>
        <translation>%1: la sesión aún no tiene ningún ensayo completado</translation>
    </message>
</context>
<context>
    <name>finlab::ui::TailPanel</name>
    <message>
        <location filename="../ui/tail_panel.cpp" line="116"/>
        <source>Largest a at b = %1°, f = %2 Hz: %3° (a + |b| ≤ %4°, a·f ≤ %5 °·Hz)</source>
        <translation>a máxima con b = %1°, f = %2 Hz: %3° (a + |b| ≤ %4°, a·f ≤ %5 °·Hz)</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="132"/>
        <source>Refused: %1</source>
        <translation>Rechazado: %1</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="135"/>
        <source>Flapping: a = %1°, b = %2°, f = %3 Hz</source>
        <translation>Oscilando: a = %1°, b = %2°, f = %3 Hz</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="142"/>
        <source>Tail centred</source>
        <translation>Cola centrada</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="151"/>
        <source>Apply</source>
        <translation>Aplicar</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="151"/>
        <source>Start flapping</source>
        <translation>Empezar a oscilar</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="163"/>
        <source>a (deg)</source>
        <translation>a (grados)</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="164"/>
        <source>b (deg)</source>
        <translation>b (grados)</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="165"/>
        <source>f (Hz)</source>
        <translation>f (Hz)</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="166"/>
        <source>Amplitude of the tail&apos;s oscillation</source>
        <translation>Amplitud de la oscilación de la cola</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="168"/>
        <source>Offset of the oscillation: steers the robot left or right</source>
        <translation>Desplazamiento de la oscilación: gira el robot a izquierda o derecha</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="170"/>
        <source>Flapping frequency</source>
        <translation>Frecuencia de oscilación</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="172"/>
        <source>The rig&apos;s limits for the current offset and frequency</source>
        <translation>Los límites del banco para el desplazamiento y la frecuencia actuales</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="173"/>
        <source>Why the rig would refuse this command</source>
        <translation>Por qué el banco rechazaría esta orden</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="174"/>
        <source>Stop flapping</source>
        <translation>Parar la oscilación</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="175"/>
        <source>Stop flapping and centre the tail</source>
        <translation>Parar la oscilación y centrar la cola</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="176"/>
        <source>Send a, b, f to the tail (phase-continuous when already flapping)</source>
        <translation>Enviar a, b, f a la cola (con fase continua si ya oscila)</translation>
    </message>
</context>
<context>
    <name>finlab::ui::TowControls</name>
    <message>
        <location filename="../ui/tow_controls.cpp" line="67"/>
        <source>Tow stopped</source>
        <translation>Remolque detenido</translation>
    </message>
    <message>
        <location filename="../ui/tow_controls.cpp" line="74"/>
        <source>Tow refused: %1</source>
        <translation>Remolque rechazado: %1</translation>
    </message>
    <message>
        <location filename="../ui/tow_controls.cpp" line="77"/>
        <source>Towing at %1 m/s for %2 s</source>
        <translation>Remolcando a %1 m/s durante %2 s</translation>
    </message>
    <message>
        <location filename="../ui/tow_controls.cpp" line="85"/>
        <source>Stop tow</source>
        <translation>Detener remolque</translation>
    </message>
    <message>
        <location filename="../ui/tow_controls.cpp" line="85"/>
        <location filename="../ui/tow_controls.cpp" line="104"/>
        <source>Tow</source>
        <translation>Remolcar</translation>
    </message>
    <message>
        <location filename="../ui/tow_controls.cpp" line="91"/>
        <source>Travels %1 m of the tank&apos;s %2 m</source>
        <translation>Recorre %1 m de los %2 m del tanque</translation>
    </message>
    <message>
        <location filename="../ui/tow_controls.cpp" line="105"/>
        <source>Speed along the fish&apos;s heading at which the rig is towed through the tank (a simulated current)</source>
        <translation>Velocidad, en la dirección del pez, a la que se remolca el banco por el tanque (una corriente simulada)</translation>
    </message>
    <message>
        <location filename="../ui/tow_controls.cpp" line="106"/>
        <source>How long the tow lasts; it stops by itself then</source>
        <translation>Cuánto dura el remolque; después se detiene solo</translation>
    </message>
    <message>
        <location filename="../ui/tow_controls.cpp" line="107"/>
        <source>Tow the rig at this speed for this time, or stop the tow</source>
        <translation>Remolcar el banco a esta velocidad durante este tiempo, o detener el remolque</translation>
    </message>
    <message>
        <location filename="../ui/tow_controls.cpp" line="108"/>
        <source>How far the tow takes the fish, against the tank&apos;s length</source>
        <translation>Hasta dónde lleva el remolque al pez, frente a la longitud del tanque</translation>
    </message>
</context>
<context>
    <name>finlab::ui::TuningPanel</name>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="198"/>
        <source>K %1 N/deg, τ %2 s, L %3 s</source>
        <translation>K %1 N/grado, τ %2 s, L %3 s</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="380"/>
        <source>Load a FOPDT model (a fit-step JSON, or Tune this model… in the model view)</source>
        <translation>Cargue un modelo FOPDT (un JSON de fit-step, o «Ajustar un controlador con este modelo…» en la vista de modelos)</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="399"/>
        <source> rad/s</source>
        <translation> rad/s</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="400"/>
        <source> deg/N</source>
        <translation> grados/N</translation>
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
        <translation>INESTABLE: el lazo no tiene margen de fase positivo o su margen de ganancia es menor que 1</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="366"/>
        <location filename="../ui/tuning/tuning_panel.cpp" line="367"/>
        <source>reference</source>
        <translation>referencia</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="366"/>
        <location filename="../ui/tuning/tuning_panel.cpp" line="367"/>
        <source>force on the model</source>
        <translation>fuerza sobre el modelo</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="419"/>
        <source>Simulated step to %1 N</source>
        <translation>Escalón simulado a %1 N</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="420"/>
        <source>Simulated half-sine %1 → %2 N, period %3 s</source>
        <translation>Semiseno simulado %1 → %2 N, periodo %3 s</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="371"/>
        <source>t (s)</source>
        <translation>t (s)</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="361"/>
        <source>Simulated step</source>
        <translation>Escalón simulado</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="361"/>
        <source>Simulated half-sine</source>
        <translation>Semiseno simulado</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="371"/>
        <source>force (N)</source>
        <translation>fuerza (N)</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="449"/>
        <source>Load a FOPDT model first</source>
        <translation>Cargue primero un modelo FOPDT</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="458"/>
        <source>Paper %1</source>
        <translation>%1 del artículo</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="459"/>
        <source>%1 by hand</source>
        <translation>%1 a mano</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="474"/>
        <source>The feedforward needs a static model: load a finlab fit JSON</source>
        <translation>La prealimentación necesita un modelo estático: cargue un JSON de finlab fit</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="489"/>
        <source>Open a FOPDT model</source>
        <translation>Abrir un modelo FOPDT</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="489"/>
        <location filename="../ui/tuning/tuning_panel.cpp" line="497"/>
        <source>Model JSON (*.json)</source>
        <translation>JSON de modelo (*.json)</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="497"/>
        <source>Open a static model</source>
        <translation>Abrir un modelo estático</translation>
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
        <translation>Ziegler–Nichols, respuesta al escalón</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="519"/>
        <source>Ziegler–Nichols, ultimate cycle</source>
        <translation>Ziegler–Nichols, ciclo último</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="520"/>
        <source>Cohen–Coon</source>
        <translation>Cohen–Coon</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="522"/>
        <source>IMC with the Smith predictor</source>
        <translation>IMC con el predictor de Smith</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="523"/>
        <source>By hand</source>
        <translation>A mano</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="531"/>
        <source>The paper&apos;s %1, Kp %2</source>
        <translation>%1 del artículo, Kp %2</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="532"/>
        <source>The paper&apos;s %1, Kp %2, Ki %3</source>
        <translation>%1 del artículo, Kp %2, Ki %3</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="540"/>
        <source>The gains as typed: finlab track --gains KP,KI,KD</source>
        <translation>Las ganancias escritas: finlab track --gains KP,KI,KD</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="542"/>
        <source>On the command line: finlab tune --smith</source>
        <translation>En la línea de órdenes: finlab tune --smith</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="544"/>
        <location filename="../ui/tuning/tuning_panel.cpp" line="573"/>
        <source>On the command line: finlab track --controller %1</source>
        <translation>En la línea de órdenes: finlab track --controller %1</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="545"/>
        <source>On the command line: finlab tune --rule %1</source>
        <translation>En la línea de órdenes: finlab tune --rule %1</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="550"/>
        <source>Model K e^(−Ls) / (τs + 1)</source>
        <translation>Modelo K e^(−Ls) / (τs + 1)</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="552"/>
        <source>No model</source>
        <translation>Sin modelo</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="553"/>
        <source>Load FOPDT model…</source>
        <translation>Cargar modelo FOPDT…</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="554"/>
        <source>Controller (parallel form, seconds)</source>
        <translation>Controlador (forma paralela, segundos)</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="555"/>
        <source>Type</source>
        <translation>Tipo</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="556"/>
        <source>Tuning</source>
        <translation>Ajuste</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="557"/>
        <source>Kp (deg/N)</source>
        <translation>Kp (grados/N)</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="557"/>
        <source>Ki (deg/(N s))</source>
        <translation>Ki (grados/(N s))</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="557"/>
        <source>Kd (deg s/N)</source>
        <translation>Kd (grados s/N)</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="557"/>
        <source>Tf (s)</source>
        <translation>Tf (s)</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="559"/>
        <source>Feedforward (static model inverse)</source>
        <translation>Prealimentación (inversa del modelo estático)</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="560"/>
        <source>Dead-time compensation (Smith predictor)</source>
        <translation>Compensación del tiempo muerto (predictor de Smith)</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="561"/>
        <source>Load static model…</source>
        <translation>Cargar modelo estático…</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="563"/>
        <source>On the rig the feedforward inverts a finlab fit model; on the simulated model it is r / K.</source>
        <translation>En el banco la prealimentación invierte un modelo de finlab fit; sobre el modelo simulado es r / K.</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="564"/>
        <source>Loop on the model</source>
        <translation>Lazo sobre el modelo</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="583"/>
        <source>The tuning rules of finlab tune, IMC on the delay-free model with the Smith predictor, the paper&apos;s gains, or by hand (edit the gains)</source>
        <translation>Las reglas de sintonía de finlab tune, IMC sobre el modelo sin retardo con el predictor de Smith, las ganancias del artículo, o a mano (editar las ganancias)</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="521"/>
        <location filename="../ui/tuning/tuning_panel.cpp" line="565"/>
        <source>Phase margin</source>
        <translation>Margen de fase</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="197"/>
        <source>from %1 to %2</source>
        <translation>de %1 a %2</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="565"/>
        <source>Gain margin</source>
        <translation>Margen de ganancia</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="565"/>
        <source>Ms</source>
        <translation>Ms</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="565"/>
        <source>Crossover</source>
        <translation>Cruce</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="565"/>
        <source>Ultimate gain</source>
        <translation>Ganancia última</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="566"/>
        <source>Ultimate period</source>
        <translation>Periodo último</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="566"/>
        <source>Step overshoot</source>
        <translation>Sobreimpulso al escalón</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="566"/>
        <source>Step rise (10–90 %)</source>
        <translation>Subida al escalón (10–90 %)</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="567"/>
        <source>Step settling (2 %)</source>
        <translation>Establecimiento al escalón (2 %)</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="567"/>
        <source>Half-sine RMSE</source>
        <translation>RMSE del semiseno</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="569"/>
        <source>Read a FOPDT model: the JSON of finlab fit-step or of the model view</source>
        <translation>Leer un modelo FOPDT: el JSON de finlab fit-step o de la vista de modelos</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="582"/>
        <source>P, PI or PID, parallel form: u = Kp e + Ki ∫e dt + Kd de/dt</source>
        <translation>P, PI o PID, forma paralela: u = Kp e + Ki ∫e dt + Kd de/dt</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="585"/>
        <source>Add the static model&apos;s inverse to the command (the ff- controllers of finlab track)</source>
        <translation>Sumar a la orden la inversa del modelo estático (los controladores ff- de finlab track)</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="586"/>
        <source>Feed the controller the force the model predicts once its dead time has passed (the smith- controllers of finlab track); the margins are those of the loop with the predictor</source>
        <translation>Dar al controlador la fuerza que el modelo predice una vez pasado su tiempo muerto (los controladores smith- de finlab track); los márgenes son los del lazo con el predictor</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="588"/>
        <source>Read a static model (finlab fit JSON) for the feedforward on the rig</source>
        <translation>Leer un modelo estático (JSON de finlab fit) para la prealimentación en el banco</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="589"/>
        <source>Proportional gain, deg of amplitude per N of error</source>
        <translation>Ganancia proporcional, grados de amplitud por N de error</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="590"/>
        <source>Integral gain, deg per N·s</source>
        <translation>Ganancia integral, grados por N·s</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="591"/>
        <source>Derivative gain, deg·s per N</source>
        <translation>Ganancia derivativa, grados·s por N</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="592"/>
        <source>Derivative filter time constant (0: Td / 10)</source>
        <translation>Constante de tiempo del filtro derivativo (0: Td / 10)</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="593"/>
        <source>Closed-loop step response simulated on the model, delay exact</source>
        <translation>Respuesta al escalón en lazo cerrado simulada sobre el modelo, con el retardo exacto</translation>
    </message>
    <message>
        <location filename="../ui/tuning/tuning_panel.cpp" line="594"/>
        <source>Closed-loop response to the half-sine reference simulated on the model</source>
        <translation>Respuesta en lazo cerrado a la referencia semiseno simulada sobre el modelo</translation>
    </message>
</context>
</TS>
