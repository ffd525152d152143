<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="es_ES">
<context>
    <name>main</name>
    <message>
        <location filename="../app/studio/StudioMain.cpp" line="28" />
        <source>PatrolStudio: plan police patrol routes with cooperative multi-agent RL.</source>
        <translation>PatrolStudio: planifica rutas de patrulla policial con aprendizaje por refuerzo multiagente cooperativo.</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioMain.cpp" line="32" />
        <source>Project file (.patrolproj) to open; default: the bundled Mesa sample.</source>
        <translation>Archivo de proyecto (.patrolproj) que abrir; por defecto, la muestra de Mesa incluida.</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioMain.cpp" line="34" />
        <source>Save the window to FILE once the grid is shown, then quit.</source>
        <translation>Guarda la ventana en FILE cuando se muestre la cuadrícula y sale.</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioMain.cpp" line="38" />
        <source>User interface language (en, es); default: the system's, or the one saved in the settings.</source>
        <translation>Idioma de la interfaz (en, es); por defecto, el del sistema o el guardado en la configuración.</translation>
    </message>
</context>
<context>
    <name>patrol::MapRenderer</name>
    <message>
        <location filename="../widgets/MapRenderer.cpp" line="463" />
        <source>%1 km</source>
        <translation>%1 km</translation>
    </message>
    <message>
        <location filename="../widgets/MapRenderer.cpp" line="463" />
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
    <message>
        <location filename="../widgets/MapRenderer.cpp" line="499" />
        <source>N</source>
        <translation>N</translation>
    </message>
    <message>
        <location filename="../widgets/MapRenderer.cpp" line="517" />
        <source>Other (%1)</source>
        <translation>Otros (%1)</translation>
    </message>
    <message>
        <location filename="../widgets/MapRenderer.cpp" line="517" />
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <location filename="../widgets/MapRenderer.cpp" line="519" />
        <source>Crime, kept (%1)</source>
        <translation>Delito, conservado (%1)</translation>
    </message>
    <message>
        <location filename="../widgets/MapRenderer.cpp" line="522" />
        <source>Crime, dropped (%1)</source>
        <translation>Delito, descartado (%1)</translation>
    </message>
    <message>
        <location filename="../widgets/MapRenderer.cpp" line="526" />
        <source>Zone</source>
        <translation>Zona</translation>
    </message>
    <message>
        <location filename="../widgets/MapRenderer.cpp" line="528" />
        <source>Top %1 cells</source>
        <translation>Las %1 celdas con mayor σ</translation>
    </message>
    <message>
        <location filename="../widgets/MapRenderer.cpp" line="530" />
        <source>σ (est), log scale</source>
        <translation>σ (est), escala logarítmica</translation>
    </message>
    <message>
        <location filename="../widgets/MapRenderer.cpp" line="530" />
        <source>σ (est)</source>
        <translation>σ (est)</translation>
    </message>
</context>
<context>
    <name>patrol::VertexEditTool</name>
    <message>
        <location filename="../widgets/VertexEditTool.cpp" line="40" />
        <source>Edit refused at vertex %1: the zone would cross itself (at vertex %2)</source>
        <translation>Edición rechazada en el vértice %1: la zona se cortaría a sí misma (en el vértice %2)</translation>
    </message>
</context>
<context>
    <name>patrol::ZoneDrawTool</name>
    <message>
        <location filename="../widgets/ZoneDrawTool.cpp" line="21" />
        <source>Vertex %1 refused: its edge would cross edge %2–%3 and make the zone self-intersecting</source>
        <translation>Vértice %1 rechazado: su lado cortaría el lado %2–%3 y la zona se autointersecaría</translation>
    </message>
    <message>
        <location filename="../widgets/ZoneDrawTool.cpp" line="86" />
        <source>A zone needs at least 3 vertices (%1 so far)</source>
        <translation>Una zona necesita al menos 3 vértices (%1 hasta ahora)</translation>
    </message>
    <message>
        <location filename="../widgets/ZoneDrawTool.cpp" line="90" />
        <source>Cannot close the zone: the edge from vertex %1 back to vertex 1 would cross edge %2–%3</source>
        <translation>No se puede cerrar la zona: el lado del vértice %1 al vértice 1 cortaría el lado %2–%3</translation>
    </message>
</context>
<context>
    <name>patrol::studio::AddZoneCommand</name>
    <message>
        <location filename="../app/studio/AddZoneCommand.cpp" line="10" />
        <source>Add zone “%1”</source>
        <translation>Añadir la zona «%1»</translation>
    </message>
</context>
<context>
    <name>patrol::studio::LayersDock</name>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="17" />
        <source>Heat map (σ)</source>
        <translation>Mapa de calor (σ)</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="18" />
        <source>Streets</source>
        <translation>Calles</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="19" />
        <source>Graph edges</source>
        <translation>Aristas del grafo</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="20" />
        <source>Crimes</source>
        <translation>Delitos</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="21" />
        <source>Top-ψ cells</source>
        <translation>Celdas top-ψ</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="22" />
        <source>Zones</source>
        <translation>Zonas</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="34" />
        <source>Layers</source>
        <translation>Capas</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="50" />
        <source>Opacity of the selected layer</source>
        <translation>Opacidad de la capa seleccionada</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="51" />
        <source>&amp;Opacity:</source>
        <translation>&amp;Opacidad:</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="52" />
        <source>&amp;Log scale</source>
        <translation>Escala &amp;logarítmica</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="53" />
        <source>Colour the heat map by log(1 + σ)</source>
        <translation>Colorea el mapa de calor según log(1 + σ)</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="54" />
        <source>Heat map:</source>
        <translation>Mapa de calor:</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="57" />
        <source>How many cells of highest σ the top-ψ layer outlines</source>
        <translation>Cuántas celdas de mayor σ resalta la capa top-ψ</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="58" />
        <source>Top &amp;ψ:</source>
        <translation>Top &amp;ψ:</translation>
    </message>
</context>
<context>
    <name>patrol::studio::MainWindow</name>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="74" />
        <source>History</source>
        <translation>Historial</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="77" />
        <source>&lt;opened project&gt;</source>
        <translation>&lt;proyecto abierto&gt;</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="101" />
        <source>Move vertex %1</source>
        <translation>Mover el vértice %1</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="104" />
        <source>Insert vertex %1</source>
        <translation>Insertar el vértice %1</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="123" />
        <source>Grid build cancelled</source>
        <translation>Construcción de la cuadrícula cancelada</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="165" />
        <source>&amp;File</source>
        <translation>&amp;Archivo</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="166" />
        <source>&amp;Open Project…</source>
        <translation>&amp;Abrir proyecto…</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="168" />
        <source>Open Project</source>
        <translation>Abrir proyecto</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="169" />
        <location filename="../app/studio/MainWindow.cpp" line="176" />
        <location filename="../app/studio/MainWindow.cpp" line="185" />
        <source>PatrolStudio projects (*.patrolproj)</source>
        <translation>Proyectos de PatrolStudio (*.patrolproj)</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="173" />
        <source>&amp;Save Project</source>
        <translation>&amp;Guardar proyecto</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="176" />
        <source>Save Project</source>
        <translation>Guardar proyecto</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="183" />
        <source>Save Project &amp;As…</source>
        <translation>Guardar proyecto &amp;como…</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="185" />
        <source>Save Project As</source>
        <translation>Guardar proyecto como</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="189" />
        <source>&amp;Export Map…</source>
        <translation>&amp;Exportar mapa…</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="189" />
        <source>Ctrl+E</source>
        <translation>Ctrl+E</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="191" />
        <source>Export Map</source>
        <translation>Exportar mapa</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="191" />
        <source>PNG image (*.png);;SVG drawing (*.svg)</source>
        <translation>Imagen PNG (*.png);;Dibujo SVG (*.svg)</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="195" />
        <source>&amp;Quit</source>
        <translation>&amp;Salir</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="197" />
        <source>Open &amp;Recent</source>
        <translation>Abrir &amp;reciente</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="207" />
        <source>&amp;Edit</source>
        <translation>&amp;Editar</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="208" />
        <source>&amp;Undo</source>
        <translation>&amp;Deshacer</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="212" />
        <source>&amp;Redo</source>
        <translation>&amp;Rehacer</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="214" />
        <location filename="../app/studio/MainWindow.cpp" line="225" />
        <source>Ctrl+Shift+Z</source>
        <translation>Ctrl+Shift+Z</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="218" />
        <source>&amp;View</source>
        <translation>&amp;Ver</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="219" />
        <source>Zoom &amp;In</source>
        <translation>&amp;Acercar</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="221" />
        <source>Zoom &amp;Out</source>
        <translation>A&amp;lejar</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="223" />
        <source>Zoom to &amp;Extent</source>
        <translation>Ver &amp;todo</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="223" />
        <source>Ctrl+Shift+F</source>
        <translation>Ctrl+Shift+F</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="225" />
        <source>Zoom to &amp;Zone</source>
        <translation>Ver la &amp;zona</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="226" />
        <source>Ctrl+Shift+J</source>
        <translation>Ctrl+Shift+J</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="228" />
        <source>Zoom to &amp;Grid</source>
        <translation>Ver la &amp;cuadrícula</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="228" />
        <source>Ctrl+Shift+G</source>
        <translation>Ctrl+Shift+G</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="232" />
        <source>&amp;Pan</source>
        <translation>&amp;Desplazar</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="232" />
        <source>P</source>
        <translation>P</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="238" />
        <source>&amp;Panels</source>
        <translation>&amp;Paneles</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="241" />
        <source>&amp;Zone</source>
        <translation>&amp;Zona</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="242" />
        <source>&amp;Draw Zone</source>
        <translation>&amp;Dibujar zona</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="242" />
        <source>Ctrl+D</source>
        <translation>Ctrl+D</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="243" />
        <source>Click the vertices; double-click or Enter to finish, Esc to cancel, Backspace to remove the last vertex</source>
        <translation>Haga clic en los vértices; doble clic o Intro para terminar, Esc para cancelar, Retroceso para quitar el último vértice</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="246" />
        <source>&amp;Edit Vertices</source>
        <translation>&amp;Editar vértices</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="246" />
        <source>Ctrl+Shift+E</source>
        <translation>Ctrl+Shift+E</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="247" />
        <source>Drag a vertex of the selected zone to move it; double-click an edge to insert one</source>
        <translation>Arrastre un vértice de la zona seleccionada para moverlo; doble clic en un lado para insertar uno</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="254" />
        <source>&amp;Rename Zone…</source>
        <translation>&amp;Renombrar zona…</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="254" />
        <source>F2</source>
        <translation>F2</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="260" />
        <source>Rename Zone</source>
        <translation>Renombrar zona</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="260" />
        <source>Name:</source>
        <translation>Nombre:</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="264" />
        <source>De&amp;lete Zone</source>
        <translation>&amp;Borrar zona</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="264" />
        <source>Ctrl+Del</source>
        <translation>Ctrl+Del</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="266" />
        <source>&amp;Import Zone…</source>
        <translation>&amp;Importar zona…</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="266" />
        <source>Ctrl+Shift+I</source>
        <translation>Ctrl+Shift+I</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="268" />
        <location filename="../app/studio/MainWindow.cpp" line="273" />
        <location filename="../app/studio/MainWindow.cpp" line="279" />
        <source>Import Zone</source>
        <translation>Importar zona</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="269" />
        <source>Polygon layers (*.geojson *.json *.gpkg *.shp *.fgb *.kml);;All files (*)</source>
        <translation>Capas de polígonos (*.geojson *.json *.gpkg *.shp *.fgb *.kml);;Todos los archivos (*)</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="273" />
        <source>Attribute that names the zone (empty: the first polygon):</source>
        <translation>Atributo que nombra la zona (vacío: el primer polígono):</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="279" />
        <source>Value of %1 for the zone:</source>
        <translation>Valor de %1 para la zona:</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="290" />
        <source>&amp;Grid</source>
        <translation>&amp;Cuadrícula</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="291" />
        <source>&amp;Build Grid</source>
        <translation>&amp;Construir cuadrícula</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="291" />
        <source>Ctrl+B</source>
        <translation>Ctrl+B</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="293" />
        <source>&amp;Cancel Build</source>
        <translation>Ca&amp;ncelar construcción</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="293" />
        <source>Ctrl+.</source>
        <translation>Ctrl+.</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="296" />
        <source>E&amp;xport Grid…</source>
        <translation>E&amp;xportar cuadrícula…</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="296" />
        <source>Ctrl+Shift+X</source>
        <translation>Ctrl+Shift+X</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="298" />
        <source>Export Grid</source>
        <translation>Exportar cuadrícula</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="299" />
        <source>GeoPackage (*.gpkg);;Cell table (*.jsonl);;Statistics CSV (*.csv);;Statistics JSON (*.json)</source>
        <translation>GeoPackage (*.gpkg);;Tabla de celdas (*.jsonl);;Estadísticas CSV (*.csv);;Estadísticas JSON (*.json)</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="307" />
        <source>&amp;Language</source>
        <translation>&amp;Idioma</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="310" />
        <source>System default</source>
        <translation>Predeterminado del sistema</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="319" />
        <source>The language changes the next time PatrolStudio starts</source>
        <translation>El idioma cambiará la próxima vez que se inicie PatrolStudio</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="323" />
        <source>&amp;Help</source>
        <translation>A&amp;yuda</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="324" />
        <source>&amp;About PatrolStudio</source>
        <translation>&amp;Acerca de PatrolStudio</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="326" />
        <source>About PatrolStudio</source>
        <translation>Acerca de PatrolStudio</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="327" />
        <source>&lt;b&gt;PatrolStudio %1&lt;/b&gt;&lt;p&gt;Plans police patrol routes with cooperative multi-agent reinforcement learning (after Palma-Borda et al., “Cooperative Patrol Routing”).&lt;/p&gt;</source>
        <translation>&lt;b&gt;PatrolStudio %1&lt;/b&gt;&lt;p&gt;Planifica rutas de patrulla policial con aprendizaje por refuerzo multiagente cooperativo (según Palma-Borda et al., «Cooperative Patrol Routing»).&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="333" />
        <source>Main</source>
        <translation>Principal</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="384" />
        <source>Recover Project</source>
        <translation>Recuperar proyecto</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="385" />
        <source>PatrolStudio did not close normally while “%1” had unsaved changes.
Recover them from the autosave of %2?</source>
        <translation>PatrolStudio no se cerró con normalidad cuando «%1» tenía cambios sin guardar.
¿Recuperarlos del autoguardado de %2?</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="413" />
        <location filename="../app/studio/MainWindow.cpp" line="814" />
        <source>Zone %1</source>
        <translation>Zona %1</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="449" />
        <source>Saved %1</source>
        <translation>Guardado %1</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="462" />
        <source>PatrolStudio map</source>
        <translation>Mapa de PatrolStudio</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="465" />
        <source>map export %1: the file cannot be written</source>
        <translation>exportación del mapa %1: no se puede escribir el archivo</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="479" />
        <source>map export %1: the file cannot be written (use .png or .svg)</source>
        <translation>exportación del mapa %1: no se puede escribir el archivo (use .png o .svg)</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="483" />
        <location filename="../app/studio/MainWindow.cpp" line="667" />
        <source>Exported %1</source>
        <translation>Exportado %1</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="490" />
        <source>Build grid: the project has no zone; draw or import one first</source>
        <translation>Construir cuadrícula: el proyecto no tiene ninguna zona; dibuje o importe una primero</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="494" />
        <source>Building the grid…</source>
        <translation>Construyendo la cuadrícula…</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="541" />
        <source>M %1 · zone nodes %2 · aux %3 · edges %4 · %5 km² · crimes kept %6, dropped %7</source>
        <translation>M %1 · nodos de zona %2 · aux %3 · aristas %4 · %5 km² · delitos conservados %6, descartados %7</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="558" />
        <source>E %1  N %2 m</source>
        <translation>E %1  N %2 m</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="574" />
        <source>1 : %1</source>
        <translation>1 : %1</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="582" />
        <location filename="../app/studio/MainWindow.cpp" line="882" />
        <source>PatrolStudio</source>
        <translation>PatrolStudio</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="604" />
        <source>Untitled</source>
        <translation>Sin título</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="606" />
        <source>%1%2 — PatrolStudio</source>
        <translation>%1%2 — PatrolStudio</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="616" />
        <source>The %1 file %2 is missing</source>
        <translation>Falta el archivo de %1 %2</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="619" />
        <source>Locate the %1 file %2</source>
        <translation>Localice el archivo de %1 %2</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="626" />
        <source>streets</source>
        <translation>calles</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="627" />
        <source>crimes</source>
        <translation>delitos</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="630" />
        <source>zone %1</source>
        <translation>zona %1</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="650" />
        <source>Export grid: there is no grid yet; build one first</source>
        <translation>Exportar cuadrícula: aún no hay cuadrícula; construya una primero</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="655" />
        <source>Export grid %1: the file name must end in .gpkg, .jsonl, .csv or .json</source>
        <translation>Exportar cuadrícula %1: el nombre del archivo debe terminar en .gpkg, .jsonl, .csv o .json</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="733" />
        <source>Autosave failed: %1</source>
        <translation>Falló el autoguardado: %1</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="763" />
        <source>&amp;%1 %2</source>
        <translation>&amp;%1 %2</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="808" />
        <source>Draw zone: build a grid first, so that the studio knows the working CRS</source>
        <translation>Dibujar zona: construya primero una cuadrícula para que el estudio conozca el SRC de trabajo</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="844" />
        <source>Import zone: the file %1 does not exist</source>
        <translation>Importar zona: el archivo %1 no existe</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="863" />
        <source>Rename zone to “%1”</source>
        <translation>Renombrar la zona a «%1»</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="882" />
        <source>Save the changes to the project before closing?</source>
        <translation>¿Guardar los cambios del proyecto antes de cerrar?</translation>
    </message>
</context>
<context>
    <name>patrol::studio::RemoveZoneCommand</name>
    <message>
        <location filename="../app/studio/RemoveZoneCommand.cpp" line="10" />
        <source>Delete zone “%1”</source>
        <translation>Borrar la zona «%1»</translation>
    </message>
</context>
<context>
    <name>patrol::studio::ScenarioDock</name>
    <message>
        <location filename="../app/studio/ScenarioDock.cpp" line="13" />
        <source>Scenario</source>
        <translation>Escenario</translation>
    </message>
    <message>
        <location filename="../app/studio/ScenarioDock.cpp" line="20" />
        <source>&amp;Zone:</source>
        <translation>&amp;Zona:</translation>
    </message>
    <message>
        <location filename="../app/studio/ScenarioDock.cpp" line="24" />
        <location filename="../app/studio/ScenarioDock.cpp" line="30" />
        <source> m</source>
        <translation> m</translation>
    </message>
    <message>
        <location filename="../app/studio/ScenarioDock.cpp" line="25" />
        <source>Side s of a grid cell, 5 to 1000 m</source>
        <translation>Lado s de una celda de la cuadrícula, de 5 a 1000 m</translation>
    </message>
    <message>
        <location filename="../app/studio/ScenarioDock.cpp" line="26" />
        <source>&amp;Cell size:</source>
        <translation>Tamaño de &amp;celda:</translation>
    </message>
    <message>
        <location filename="../app/studio/ScenarioDock.cpp" line="31" />
        <source>Crimes farther than D from every street are dropped; 0 counts the raw points</source>
        <translation>Se descartan los delitos a más de D de toda calle; 0 cuenta los puntos sin ajustar</translation>
    </message>
    <message>
        <location filename="../app/studio/ScenarioDock.cpp" line="32" />
        <source>&amp;Snap distance:</source>
        <translation>Distancia de &amp;ajuste:</translation>
    </message>
    <message>
        <location filename="../app/studio/ScenarioDock.cpp" line="35" />
        <source>Shift length T: the steps of one patrol episode</source>
        <translation>Duración del turno T: los pasos de un episodio de patrulla</translation>
    </message>
    <message>
        <location filename="../app/studio/ScenarioDock.cpp" line="36" />
        <source>S&amp;teps:</source>
        <translation>&amp;Pasos:</translation>
    </message>
    <message>
        <location filename="../app/studio/ScenarioDock.cpp" line="38" />
        <source>&amp;Build grid</source>
        <translation>&amp;Construir cuadrícula</translation>
    </message>
</context>
<context>
    <name>patrol::studio::StatisticsDock</name>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="12" />
        <source>Statistics</source>
        <translation>Estadísticas</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="18" />
        <source>Quantity</source>
        <translation>Magnitud</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="18" />
        <source>Value</source>
        <translation>Valor</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="47" />
        <source>Working CRS</source>
        <translation>SRC de trabajo</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="48" />
        <source>Extension</source>
        <translation>Extensión</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="48" />
        <source>%1 km²</source>
        <translation>%1 km²</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="49" />
        <source>Crime density</source>
        <translation>Densidad de delitos</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="49" />
        <source>%1 per km²</source>
        <translation>%1 por km²</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="50" />
        <source>Nodes (M)</source>
        <translation>Nodos (M)</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="51" />
        <source>Edges</source>
        <translation>Aristas</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="52" />
        <source>Zone nodes</source>
        <translation>Nodos de zona</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="53" />
        <source>Auxiliary nodes</source>
        <translation>Nodos auxiliares</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="54" />
        <source>Walkable cells (map)</source>
        <translation>Celdas transitables (mapa)</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="55" />
        <source>Box (rows × cols)</source>
        <translation>Caja (filas × columnas)</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="55" />
        <source>%1 × %2</source>
        <translation>%1 × %2</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="56" />
        <source>Crime points</source>
        <translation>Puntos de delito</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="57" />
        <source>Crimes kept</source>
        <translation>Delitos conservados</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="58" />
        <source>Crimes in zone nodes</source>
        <translation>Delitos en nodos de zona</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="59" />
        <source>Dropped: too far from a street</source>
        <translation>Descartados: demasiado lejos de una calle</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="60" />
        <source>Dropped: outside the kept cells</source>
        <translation>Descartados: fuera de las celdas conservadas</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="61" />
        <source>Median snap distance</source>
        <translation>Mediana de la distancia de ajuste</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="61" />
        <location filename="../app/studio/StatisticsDock.cpp" line="62" />
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="62" />
        <source>Maximum snap distance</source>
        <translation>Distancia de ajuste máxima</translation>
    </message>
</context>
<context>
    <name>patrol::studio::ZoneListModel</name>
    <message>
        <location filename="../app/studio/ZoneListModel.cpp" line="32" />
        <source>From %1</source>
        <translation>De %1</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/studio/ZoneListModel.cpp" line="32" />
        <source>Drawn, %n vertices</source>
        <translation>
            <numerusform>Dibujada, %n vértice</numerusform><numerusform>Dibujada, %n vértices</numerusform></translation>
    </message>
    <message>
        <location filename="../app/studio/ZoneListModel.cpp" line="104" />
        <source>zone "%1": a vertex lies outside the working CRS's area and cannot be converted to longitude/latitude</source>
        <translation>zona «%1»: un vértice está fuera del área del SRC de trabajo y no se puede convertir a longitud/latitud</translation>
    </message>
</context>
</TS>