<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="es_ES">
<context>
    <name>finlab::ui::ChartView</name>
    <message>
        <location filename="../ui/plot/chart_view.cpp" line="38"/>
        <source>%1: the file name must end in .png, .svg or .pdf</source>
        <translation>%1: el nombre del archivo debe terminar en .png, .svg o .pdf</translation>
    </message>
    <message>
        <location filename="../ui/plot/chart_view.cpp" line="42"/>
        <source>%1: the size %2 x %3 is outside 16..20000 pixels</source>
        <translation>%1: el tamaño %2 x %3 está fuera de 16..20000 píxeles</translation>
    </message>
    <message>
        <location filename="../ui/plot/chart_view.cpp" line="86"/>
        <source>%1: cannot write the image</source>
        <translation>%1: no se puede escribir la imagen</translation>
    </message>
</context>
<context>
    <name>finlab::ui::ExportDialog</name>
    <message>
        <location filename="../ui/export_dialog.cpp" line="16"/>
        <source>Export plot image</source>
        <translation>Exportar imagen del gráfico</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="16"/>
        <source>Export plot data</source>
        <translation>Exportar datos del gráfico</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="18"/>
        <source>File to write: .png, .svg or .pdf</source>
        <translation>Archivo a escribir: .png, .svg o .pdf</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="18"/>
        <source>CSV file to write</source>
        <translation>Archivo CSV a escribir</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="19"/>
        <source>Browse…</source>
        <translation>Examinar…</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="20"/>
        <source>Choose the file</source>
        <translation>Elegir el archivo</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="22"/>
        <source>Images (*.png *.svg *.pdf)</source>
        <translation>Imágenes (*.png *.svg *.pdf)</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="22"/>
        <source>CSV files (*.csv)</source>
        <translation>Archivos CSV (*.csv)</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="31"/>
        <source>File:</source>
        <translation>Archivo:</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="37"/>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="41"/>
        <source>Width of the image (points for PDF)</source>
        <translation>Ancho de la imagen (puntos en PDF)</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="42"/>
        <source>Height of the image (points for PDF)</source>
        <translation>Alto de la imagen (puntos en PDF)</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="43"/>
        <source>Width:</source>
        <translation>Ancho:</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="44"/>
        <source>Height:</source>
        <translation>Alto:</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="46"/>
        <source>Visible range</source>
        <translation>Rango visible</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="47"/>
        <source>Whole history</source>
        <translation>Todo el historial</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="49"/>
        <source>Only the rows inside the plot&apos;s time axis</source>
        <translation>Solo las filas dentro del eje de tiempo del gráfico</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="50"/>
        <source>Every row the plot holds</source>
        <translation>Todas las filas del gráfico</translation>
    </message>
    <message>
        <location filename="../ui/export_dialog.cpp" line="51"/>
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
    <name>finlab::ui::MainWindow</name>
    <message>
        <location filename="../ui/main_window.cpp" line="81"/>
        <source>Rig error, tail centred: %1</source>
        <translation>Error del banco, cola centrada: %1</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="210"/>
        <source>Stopped: tail centred</source>
        <translation>Detenido: cola centrada</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="238"/>
        <location filename="../ui/main_window.cpp" line="251"/>
        <source>Saved %1</source>
        <translation>Guardado %1</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="240"/>
        <location filename="../ui/main_window.cpp" line="253"/>
        <source>Export</source>
        <translation>Exportar</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="289"/>
        <location filename="../ui/main_window.cpp" line="372"/>
        <source>About FinLab</source>
        <translation>Acerca de FinLab</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="290"/>
        <source>&lt;h3&gt;FinLab&lt;/h3&gt;&lt;p&gt;Identifying and controlling the thrust of a fish-inspired robot&apos;s flapping tail on a force-sensor rig.&lt;/p&gt;&lt;p&gt;%1&lt;/p&gt;</source>
        <translation>&lt;h3&gt;FinLab&lt;/h3&gt;&lt;p&gt;Identificación y control del empuje de la cola oscilante de un robot inspirado en peces, en un banco con sensor de fuerza.&lt;/p&gt;&lt;p&gt;%1&lt;/p&gt;</translation>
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
        <translation>Banco</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="349"/>
        <source>Tail</source>
        <translation>Cola</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="349"/>
        <source>Recording</source>
        <translation>Grabación</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="349"/>
        <source>Force vector</source>
        <translation>Vector de fuerza</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="349"/>
        <source>Statistics</source>
        <translation>Estadísticas</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="352"/>
        <source>&amp;File</source>
        <translation>&amp;Archivo</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="352"/>
        <source>&amp;Rig</source>
        <translation>&amp;Banco</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="352"/>
        <source>&amp;Tail</source>
        <translation>&amp;Cola</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="352"/>
        <source>&amp;View</source>
        <translation>&amp;Ver</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="352"/>
        <source>&amp;Help</source>
        <translation>A&amp;yuda</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="352"/>
        <source>&amp;Language</source>
        <translation>&amp;Idioma</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="360"/>
        <source>STOP</source>
        <translation>PARAR</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="360"/>
        <source>Stop flapping and centre the tail (Esc)</source>
        <translation>Parar la oscilación y centrar la cola (Esc)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="361"/>
        <source>Disconnect</source>
        <translation>Desconectar</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="361"/>
        <source>Connect</source>
        <translation>Conectar</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="362"/>
        <source>Connect to the rig chosen in the Rig panel, or disconnect (Ctrl+K)</source>
        <translation>Conectar al banco elegido en el panel Banco, o desconectar (Ctrl+K)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="363"/>
        <source>Tare</source>
        <translation>Tara</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="363"/>
        <source>Zero the sensor with the tail held still (Ctrl+T)</source>
        <translation>Poner a cero el sensor con la cola quieta (Ctrl+T)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="364"/>
        <source>Start flapping</source>
        <translation>Empezar a oscilar</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="364"/>
        <source>Send a, b, f from the Tail panel (F5)</source>
        <translation>Enviar a, b, f del panel Cola (F5)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="365"/>
        <source>Record</source>
        <translation>Grabar</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="365"/>
        <source>Start or stop recording into a session folder (Ctrl+R)</source>
        <translation>Empezar o detener la grabación en una carpeta de sesión (Ctrl+R)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="366"/>
        <source>Open recording…</source>
        <translation>Abrir grabación…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="366"/>
        <source>Open a recorded CSV and replay it (Ctrl+O)</source>
        <translation>Abrir un CSV grabado y reproducirlo (Ctrl+O)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="367"/>
        <source>Export plot image…</source>
        <translation>Exportar imagen del gráfico…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="367"/>
        <source>Save the active plot as PNG, SVG or PDF (Ctrl+E)</source>
        <translation>Guardar el gráfico activo como PNG, SVG o PDF (Ctrl+E)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="368"/>
        <source>Export plot data…</source>
        <translation>Exportar datos del gráfico…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="368"/>
        <source>Save the data of the active plot as CSV (Ctrl+Shift+E)</source>
        <translation>Guardar los datos del gráfico activo como CSV (Ctrl+Mayús+E)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="369"/>
        <source>Pause plots</source>
        <translation>Pausar gráficos</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="369"/>
        <source>Freeze or resume the plots (Space)</source>
        <translation>Congelar o reanudar los gráficos (Espacio)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="370"/>
        <source>Follow latest</source>
        <translation>Seguir lo último</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="370"/>
        <source>Undo zoom and pan (Home)</source>
        <translation>Deshacer zoom y desplazamiento (Inicio)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="371"/>
        <source>Quit</source>
        <translation>Salir</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="371"/>
        <source>Centre the tail, close the rig and quit (Ctrl+Q)</source>
        <translation>Centrar la cola, cerrar el banco y salir (Ctrl+Q)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="372"/>
        <source>Versions of FinLab and its libraries (F1)</source>
        <translation>Versiones de FinLab y sus bibliotecas (F1)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="373"/>
        <source>Sessions…</source>
        <translation>Sesiones…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="373"/>
        <source>Past sessions: open, report, compare fins (Ctrl+Shift+O)</source>
        <translation>Sesiones anteriores: abrir, informe, comparar aletas (Ctrl+Mayús+O)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="374"/>
        <source>System language</source>
        <translation>Idioma del sistema</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="374"/>
        <source>Follow the system&apos;s language</source>
        <translation>Seguir el idioma del sistema</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="377"/>
        <source>Stop</source>
        <translation>Parar</translation>
    </message>
</context>
<context>
    <name>finlab::ui::PlotView</name>
    <message>
        <location filename="../ui/plot/plot_view.cpp" line="255"/>
        <source>%1: the plot has no data</source>
        <translation>%1: el gráfico no tiene datos</translation>
    </message>
</context>
<context>
    <name>finlab::ui::PlotsPanel</name>
    <message>
        <location filename="../ui/plots_panel.cpp" line="152"/>
        <source>Time window:</source>
        <translation>Ventana de tiempo:</translation>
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
        <translation>Todo el historial</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="156"/>
        <source>How much of the latest data the plots show</source>
        <translation>Cuánto de los datos más recientes muestran los gráficos</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="157"/>
        <source>Pause</source>
        <translation>Pausa</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="158"/>
        <source>Freeze the plots to read them; acquisition and recording go on (Space)</source>
        <translation>Congelar los gráficos para leerlos; la adquisición y la grabación continúan (Espacio)</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="159"/>
        <source>Follow</source>
        <translation>Seguir</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="160"/>
        <source>Undo zoom and pan and follow the latest data again (Home)</source>
        <translation>Deshacer zoom y desplazamiento y seguir de nuevo los últimos datos (Inicio)</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="161"/>
        <source>Export image…</source>
        <translation>Exportar imagen…</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="162"/>
        <source>Save the active plot as PNG, SVG or PDF at a chosen size</source>
        <translation>Guardar el gráfico activo como PNG, SVG o PDF al tamaño elegido</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="163"/>
        <source>Export data…</source>
        <translation>Exportar datos…</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="164"/>
        <source>Save the data behind the active plot (visible range or all) as CSV</source>
        <translation>Guardar los datos del gráfico activo (rango visible o todo) como CSV</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="165"/>
        <source>wheel: zoom · drag: pan · click / shift+click: cursors</source>
        <translation>rueda: zoom · arrastrar: desplazar · clic / mayús+clic: cursores</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="166"/>
        <source>t [s]</source>
        <translation>t [s]</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="167"/>
        <source>Raw forces</source>
        <translation>Fuerzas en bruto</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="168"/>
        <location filename="../ui/plots_panel.cpp" line="172"/>
        <source>force [N]</source>
        <translation>fuerza [N]</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="169"/>
        <source>Raw torques</source>
        <translation>Momentos en bruto</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="170"/>
        <source>torque [N·m]</source>
        <translation>momento [N·m]</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="171"/>
        <source>Forward and lateral force</source>
        <translation>Fuerza de avance y lateral</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="173"/>
        <source>Commanded tail angle</source>
        <translation>Ángulo de cola ordenado</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="174"/>
        <source>θ [deg]</source>
        <translation>θ [grados]</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="175"/>
        <source>forward</source>
        <translation>avance</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="175"/>
        <source>lateral</source>
        <translation>lateral</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="175"/>
        <source>forward (cycle)</source>
        <translation>avance (ciclo)</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="175"/>
        <source>lateral (cycle)</source>
        <translation>lateral (ciclo)</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="176"/>
        <source>θ commanded</source>
        <translation>θ ordenado</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="177"/>
        <source>Cycle-mean force [N], 0° = forward</source>
        <translation>Fuerza media por ciclo [N], 0° = avance</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="178"/>
        <source>latest cycle</source>
        <translation>último ciclo</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="178"/>
        <source>cycle means in the window</source>
        <translation>medias de ciclo en la ventana</translation>
    </message>
    <message>
        <location filename="../ui/plots_panel.cpp" line="180"/>
        <source>Click to make this the active plot (statistics, export)</source>
        <translation>Clic para hacer de este el gráfico activo (estadísticas, exportación)</translation>
    </message>
</context>
<context>
    <name>finlab::ui::PolarView</name>
    <message>
        <location filename="../ui/plot/polar_view.cpp" line="119"/>
        <source>%1: the plot has no data</source>
        <translation>%1: el gráfico no tiene datos</translation>
    </message>
</context>
<context>
    <name>finlab::ui::RecordingPanel</name>
    <message>
        <location filename="../ui/recording_panel.cpp" line="57"/>
        <source>Folder for recording sessions</source>
        <translation>Carpeta para las sesiones de grabación</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="68"/>
        <source>Open a recording</source>
        <translation>Abrir una grabación</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="69"/>
        <source>CSV files (*.csv);;All files (*)</source>
        <translation>Archivos CSV (*.csv);;Todos los archivos (*)</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="87"/>
        <source>Cannot record: %1</source>
        <translation>No se puede grabar: %1</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="90"/>
        <source>Recording into %1</source>
        <translation>Grabando en %1</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="100"/>
        <source>Recording stopped with an error: %1</source>
        <translation>La grabación se detuvo con un error: %1</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="103"/>
        <source>Recorded %1 samples to %2</source>
        <translation>Grabadas %1 muestras en %2</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="111"/>
        <source>Cannot open: %1</source>
        <translation>No se puede abrir: %1</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="114"/>
        <source>Replaying %1 (%2 samples)</source>
        <translation>Reproduciendo %1 (%2 muestras)</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="122"/>
        <source>Stop recording</source>
        <translation>Detener grabación</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="122"/>
        <source>Record</source>
        <translation>Grabar</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="128"/>
        <source>Recording: %1 samples in %2</source>
        <translation>Grabando: %1 muestras en %2</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="130"/>
        <source>Replay of %1</source>
        <translation>Reproducción de %1</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="132"/>
        <source>Not recording</source>
        <translation>Sin grabar</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="144"/>
        <source>Sessions folder:</source>
        <translation>Carpeta de sesiones:</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="145"/>
        <source>Each recording gets its own folder in here, named after its start time</source>
        <translation>Cada grabación tiene aquí su propia carpeta, con la hora de inicio como nombre</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="146"/>
        <source>Browse…</source>
        <translation>Examinar…</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="147"/>
        <source>Choose the folder for recording sessions</source>
        <translation>Elegir la carpeta para las sesiones de grabación</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="148"/>
        <source>Notes:</source>
        <translation>Notas:</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="149"/>
        <source>Free text saved as notes.txt next to the samples (editable while recording)</source>
        <translation>Texto libre guardado como notes.txt junto a las muestras (editable durante la grabación)</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="150"/>
        <source>Open recording…</source>
        <translation>Abrir grabación…</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="151"/>
        <source>Open a recorded samples CSV and replay it through the plots (Ctrl+O)</source>
        <translation>Abrir un CSV de muestras grabado y reproducirlo en los gráficos (Ctrl+O)</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="152"/>
        <source>Start or stop recording every sample into a new session folder (Ctrl+R)</source>
        <translation>Empezar o detener la grabación de cada muestra en una nueva carpeta de sesión (Ctrl+R)</translation>
    </message>
    <message>
        <location filename="../ui/recording_panel.cpp" line="153"/>
        <source>What is being recorded or replayed</source>
        <translation>Lo que se está grabando o reproduciendo</translation>
    </message>
</context>
<context>
    <name>finlab::ui::RigPanel</name>
    <message>
        <location filename="../ui/rig_panel.cpp" line="115"/>
        <source>Taring: the tail is held still for 2 s</source>
        <translation>Tarando: la cola se mantiene quieta 2 s</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="119"/>
        <source>Tare done</source>
        <translation>Tara hecha</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="119"/>
        <source>Tare failed: %1</source>
        <translation>La tara falló: %1</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="169"/>
        <source>Choose the FT300&apos;s serial port first</source>
        <translation>Elija primero el puerto serie del FT300</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="174"/>
        <source>Cannot connect: %1</source>
        <translation>No se puede conectar: %1</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="177"/>
        <source>Connected: %1</source>
        <translation>Conectado: %1</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="192"/>
        <location filename="../ui/rig_panel.cpp" line="263"/>
        <source>(none)</source>
        <translation>(ninguno)</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="201"/>
        <source>Not connected</source>
        <translation>Sin conexión</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="205"/>
        <source>Stream: %1 frames, %2 frames/s, %3 CRC errors, %4 resyncs, %5 gaps</source>
        <translation>Flujo: %1 tramas, %2 tramas/s, %3 errores de CRC, %4 resincronizaciones, %5 huecos</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="227"/>
        <source>Disconnect</source>
        <translation>Desconectar</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="227"/>
        <source>Connect</source>
        <translation>Conectar</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="233"/>
        <source>Sensor and rig:</source>
        <translation>Sensor y banco:</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="246"/>
        <source>Rig:</source>
        <translation>Banco:</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="247"/>
        <source>Simulated tank</source>
        <translation>Tanque simulado</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="248"/>
        <source>Hardware (FT300, servo, UR5)</source>
        <translation>Hardware (FT300, servo, UR5)</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="249"/>
        <source>The simulated tank rig, or the hardware on serial ports and the network</source>
        <translation>El banco de tanque simulado, o el hardware en puertos serie y en la red</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="250"/>
        <source>Simulator</source>
        <translation>Simulador</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="251"/>
        <source>Fin:</source>
        <translation>Aleta:</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="252"/>
        <source>The fin design the simulated tank reproduces (the paper&apos;s fin table)</source>
        <translation>El diseño de aleta que reproduce el tanque simulado (la tabla de aletas del artículo)</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="253"/>
        <source>Seed:</source>
        <translation>Semilla:</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="254"/>
        <source>Seed of the simulated sensor noise: the same seed gives the same run</source>
        <translation>Semilla del ruido simulado del sensor: la misma semilla da la misma ejecución</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="255"/>
        <source>Speed:</source>
        <translation>Velocidad:</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="256"/>
        <source>How much faster than real time the simulated rig runs</source>
        <translation>Cuánto más rápido que el tiempo real funciona el banco simulado</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="257"/>
        <source>Hardware</source>
        <translation>Hardware</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="258"/>
        <source>FT300 port:</source>
        <translation>Puerto del FT300:</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="259"/>
        <source>Serial port of the Robotiq FT300 force-torque sensor</source>
        <translation>Puerto serie del sensor de fuerza y momento Robotiq FT300</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="260"/>
        <source>Servo port:</source>
        <translation>Puerto del servo:</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="261"/>
        <source>Serial port of the Arduino driving the tail servo (none: sensor only)</source>
        <translation>Puerto serie del Arduino que mueve el servo de la cola (ninguno: solo sensor)</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="264"/>
        <source>UR5 host:</source>
        <translation>Host del UR5:</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="265"/>
        <source>none</source>
        <translation>ninguno</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="266"/>
        <source>Host name or address of the UR5 arm that tows the rig (empty: no tow)</source>
        <translation>Nombre o dirección del brazo UR5 que remolca el banco (vacío: sin remolque)</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="267"/>
        <source>Open the rig and start acquiring, or centre the tail and close it</source>
        <translation>Abrir el banco y empezar a adquirir, o centrar la cola y cerrarlo</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="268"/>
        <source>Tare</source>
        <translation>Tara</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="269"/>
        <source>Hold the tail still for 2 s and take the mean as the sensor&apos;s zero</source>
        <translation>Mantener la cola quieta 2 s y tomar la media como cero del sensor</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="270"/>
        <source>What the rig reports about itself; written into every recording</source>
        <translation>Lo que el banco informa de sí mismo; se escribe en cada grabación</translation>
    </message>
    <message>
        <location filename="../ui/rig_panel.cpp" line="271"/>
        <source>Frames received, rate, and frames lost to CRC errors, resyncs or gaps</source>
        <translation>Tramas recibidas, frecuencia y tramas perdidas por errores de CRC, resincronizaciones o huecos</translation>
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
        <location filename="../ui/session_status_bar.cpp" line="36"/>
        <source>dropped %1 · CRC errors %2</source>
        <translation>perdidas %1 · errores de CRC %2</translation>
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
        <location filename="../ui/session_status_bar.cpp" line="44"/>
        <source>Frames lost (gaps and resyncs) and frames rejected by their CRC</source>
        <translation>Tramas perdidas (huecos y resincronizaciones) y tramas rechazadas por su CRC</translation>
    </message>
    <message>
        <location filename="../ui/session_status_bar.cpp" line="45"/>
        <source>Recording state</source>
        <translation>Estado de la grabación</translation>
    </message>
    <message>
        <location filename="../ui/session_status_bar.cpp" line="46"/>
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
        <location filename="../ui/sessions/sessions_window.cpp" line="53"/>
        <location filename="../ui/sessions/sessions_window.cpp" line="71"/>
        <source>Fin comparison</source>
        <translation>Comparación de aletas</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_window.cpp" line="69"/>
        <source>FinLab — Sessions</source>
        <translation>FinLab — Sesiones</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_window.cpp" line="70"/>
        <source>Sessions</source>
        <translation>Sesiones</translation>
    </message>
    <message>
        <location filename="../ui/sessions/sessions_window.cpp" line="73"/>
        <source>Show more tabs</source>
        <translation>Mostrar más pestañas</translation>
    </message>
</context>
<context>
    <name>finlab::ui::StatsPanel</name>
    <message>
        <location filename="../ui/stats_panel.cpp" line="48"/>
        <source>The polar view has no cursors; pick a time plot for statistics</source>
        <translation>La vista polar no tiene cursores; elija un gráfico temporal para las estadísticas</translation>
    </message>
    <message>
        <location filename="../ui/stats_panel.cpp" line="67"/>
        <source>Cursor 1: %1 s · cursor 2: %2 s · Δt = %3 s</source>
        <translation>Cursor 1: %1 s · cursor 2: %2 s · Δt = %3 s</translation>
    </message>
    <message>
        <location filename="../ui/stats_panel.cpp" line="69"/>
        <source>Click a plot for cursor 1, shift+click for cursor 2</source>
        <translation>Clic en un gráfico para el cursor 1, mayús+clic para el cursor 2</translation>
    </message>
    <message>
        <location filename="../ui/stats_panel.cpp" line="83"/>
        <source>Series</source>
        <translation>Serie</translation>
    </message>
    <message>
        <location filename="../ui/stats_panel.cpp" line="83"/>
        <source>Mean</source>
        <translation>Media</translation>
    </message>
    <message>
        <location filename="../ui/stats_panel.cpp" line="83"/>
        <source>SD</source>
        <translation>DE</translation>
    </message>
    <message>
        <location filename="../ui/stats_panel.cpp" line="83"/>
        <source>Min</source>
        <translation>Mín</translation>
    </message>
    <message>
        <location filename="../ui/stats_panel.cpp" line="83"/>
        <source>Max</source>
        <translation>Máx</translation>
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
        <translation>Estadísticas de los datos visibles en el gráfico activo y los valores en los cursores</translation>
    </message>
    <message>
        <location filename="../ui/stats_panel.cpp" line="85"/>
        <source>Time between the two cursors</source>
        <translation>Tiempo entre los dos cursores</translation>
    </message>
    <message>
        <location filename="../ui/stats_panel.cpp" line="86"/>
        <source>The active plot</source>
        <translation>El gráfico activo</translation>
    </message>
</context>
<context>
    <name>finlab::ui::TailPanel</name>
    <message>
        <location filename="../ui/tail_panel.cpp" line="124"/>
        <source>Largest a at b = %1°, f = %2 Hz: %3° (a + |b| ≤ %4°, a·f ≤ %5 °·Hz)</source>
        <translation>a máxima con b = %1°, f = %2 Hz: %3° (a + |b| ≤ %4°, a·f ≤ %5 °·Hz)</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="140"/>
        <source>Refused: %1</source>
        <translation>Rechazado: %1</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="143"/>
        <source>Flapping: a = %1°, b = %2°, f = %3 Hz</source>
        <translation>Oscilando: a = %1°, b = %2°, f = %3 Hz</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="150"/>
        <source>Tail centred</source>
        <translation>Cola centrada</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="159"/>
        <source>Apply</source>
        <translation>Aplicar</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="159"/>
        <source>Start flapping</source>
        <translation>Empezar a oscilar</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="174"/>
        <source>a [deg]</source>
        <translation>a [grados]</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="175"/>
        <source>b [deg]</source>
        <translation>b [grados]</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="176"/>
        <source>f [Hz]</source>
        <translation>f [Hz]</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="177"/>
        <source>Amplitude of the tail&apos;s oscillation</source>
        <translation>Amplitud de la oscilación de la cola</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="179"/>
        <source>Offset of the oscillation: steers the robot left or right</source>
        <translation>Desplazamiento de la oscilación: gira el robot a izquierda o derecha</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="181"/>
        <source>Flapping frequency</source>
        <translation>Frecuencia de oscilación</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="183"/>
        <source>The rig&apos;s limits for the current offset and frequency</source>
        <translation>Los límites del banco para el desplazamiento y la frecuencia actuales</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="184"/>
        <source>Why the rig would refuse this command</source>
        <translation>Por qué el banco rechazaría esta orden</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="185"/>
        <source>Stop flapping</source>
        <translation>Parar la oscilación</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="186"/>
        <source>Stop flapping and centre the tail</source>
        <translation>Parar la oscilación y centrar la cola</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="187"/>
        <source>Send a, b, f to the tail (phase-continuous when already flapping)</source>
        <translation>Enviar a, b, f a la cola (con fase continua si ya oscila)</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="188"/>
        <source>Tow speed</source>
        <translation>Velocidad de remolque</translation>
    </message>
    <message>
        <location filename="../ui/tail_panel.cpp" line="189"/>
        <source>Speed at which the UR5 tows the rig, written into the recording&apos;s parameters</source>
        <translation>Velocidad a la que el UR5 remolca el banco, escrita en los parámetros de la grabación</translation>
    </message>
</context>
</TS>
