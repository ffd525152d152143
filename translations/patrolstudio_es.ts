<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="es_ES">
<context>
    <name>main</name>
    <message>
        <location filename="../app/studio/StudioMain.cpp" line="28"/>
        <source>PatrolStudio: plan police patrol routes with cooperative multi-agent RL.</source>
        <translation>PatrolStudio: planifica rutas de patrulla policial con aprendizaje por refuerzo multiagente cooperativo.</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioMain.cpp" line="32"/>
        <source>Project file (.patrolproj) to open; default: the bundled Mesa sample.</source>
        <translation>Archivo de proyecto (.patrolproj) que abrir; por defecto, la muestra de Mesa incluida.</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioMain.cpp" line="34"/>
        <source>Save the window to FILE once the grid is shown, then quit.</source>
        <translation>Guarda la ventana en FILE cuando se muestre la cuadrícula y sale.</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioMain.cpp" line="38"/>
        <source>User interface language (en, es); default: the system&apos;s, or the one saved in the settings.</source>
        <translation>Idioma de la interfaz (en, es); por defecto, el del sistema o el guardado en la configuración.</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioMain.cpp" line="41"/>
        <source>Start with a new, empty project instead of the sample.</source>
        <translation>Empezar con un proyecto nuevo y vacío en lugar del ejemplo.</translation>
    </message>
</context>
<context>
    <name>patrol::MapRenderer</name>
    <message>
        <location filename="../widgets/MapRenderer.cpp" line="483"/>
        <source>%1 km</source>
        <translation>%1 km</translation>
    </message>
    <message>
        <location filename="../widgets/MapRenderer.cpp" line="483"/>
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
    <message>
        <location filename="../widgets/MapRenderer.cpp" line="519"/>
        <source>N</source>
        <translation>N</translation>
    </message>
    <message>
        <location filename="../widgets/MapRenderer.cpp" line="539"/>
        <source>Other (%1)</source>
        <translation>Otros (%1)</translation>
    </message>
    <message>
        <location filename="../widgets/MapRenderer.cpp" line="539"/>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <location filename="../widgets/MapRenderer.cpp" line="541"/>
        <source>Crime, kept (%1)</source>
        <translation>Delito, conservado (%1)</translation>
    </message>
    <message>
        <location filename="../widgets/MapRenderer.cpp" line="545"/>
        <source>Crime, dropped (%1)</source>
        <translation>Delito, descartado (%1)</translation>
    </message>
    <message>
        <location filename="../widgets/MapRenderer.cpp" line="547"/>
        <source>Crime, filtered out (%1)</source>
        <translation>Delito, excluido por el filtro (%1)</translation>
    </message>
    <message>
        <location filename="../widgets/MapRenderer.cpp" line="550"/>
        <source>Zone</source>
        <translation>Zona</translation>
    </message>
    <message>
        <location filename="../widgets/MapRenderer.cpp" line="552"/>
        <source>Top %1 cells</source>
        <translation>Las %1 celdas con mayor σ</translation>
    </message>
    <message>
        <location filename="../widgets/MapRenderer.cpp" line="556"/>
        <source>σ (est), log scale</source>
        <translation>σ (est), escala logarítmica</translation>
    </message>
    <message>
        <location filename="../widgets/MapRenderer.cpp" line="556"/>
        <source>σ (est)</source>
        <translation>σ (est)</translation>
    </message>
    <message>
        <location filename="../widgets/MapRenderer.cpp" line="556"/>
        <source>Data (no grid yet)</source>
        <translation>Datos (aún sin cuadrícula)</translation>
    </message>
</context>
<context>
    <name>patrol::VertexEditTool</name>
    <message>
        <location filename="../widgets/VertexEditTool.cpp" line="40"/>
        <source>Edit refused at vertex %1: the zone would cross itself (at vertex %2)</source>
        <translation>Edición rechazada en el vértice %1: la zona se cortaría a sí misma (en el vértice %2)</translation>
    </message>
</context>
<context>
    <name>patrol::ZoneDrawTool</name>
    <message>
        <location filename="../widgets/ZoneDrawTool.cpp" line="21"/>
        <source>Vertex %1 refused: its edge would cross edge %2–%3 and make the zone self-intersecting</source>
        <translation>Vértice %1 rechazado: su lado cortaría el lado %2–%3 y la zona se autointersecaría</translation>
    </message>
    <message>
        <location filename="../widgets/ZoneDrawTool.cpp" line="86"/>
        <source>A zone needs at least 3 vertices (%1 so far)</source>
        <translation>Una zona necesita al menos 3 vértices (%1 hasta ahora)</translation>
    </message>
    <message>
        <location filename="../widgets/ZoneDrawTool.cpp" line="90"/>
        <source>Cannot close the zone: the edge from vertex %1 back to vertex 1 would cross edge %2–%3</source>
        <translation>No se puede cerrar la zona: el lado del vértice %1 al vértice 1 cortaría el lado %2–%3</translation>
    </message>
</context>
<context>
    <name>patrol::studio::AddZoneCommand</name>
    <message>
        <location filename="../app/studio/AddZoneCommand.cpp" line="10"/>
        <source>Add zone “%1”</source>
        <translation>Añadir la zona «%1»</translation>
    </message>
</context>
<context>
    <name>patrol::studio::CrimeFilterPanel</name>
    <message>
        <location filename="../app/studio/CrimeFilterPanel.cpp" line="31"/>
        <source>Crime &amp;types:</source>
        <translation>&amp;Tipos de delito:</translation>
    </message>
    <message>
        <location filename="../app/studio/CrimeFilterPanel.cpp" line="38"/>
        <source>σ counts only the checked types; uncheck a type to leave it out</source>
        <translation>σ cuenta solo los tipos marcados; desmarque un tipo para excluirlo</translation>
    </message>
    <message>
        <location filename="../app/studio/CrimeFilterPanel.cpp" line="42"/>
        <source>All</source>
        <translation>Todos</translation>
    </message>
    <message>
        <location filename="../app/studio/CrimeFilterPanel.cpp" line="43"/>
        <source>None</source>
        <translation>Ninguno</translation>
    </message>
    <message>
        <location filename="../app/studio/CrimeFilterPanel.cpp" line="50"/>
        <source>&amp;From:</source>
        <translation>&amp;Desde:</translation>
    </message>
    <message>
        <location filename="../app/studio/CrimeFilterPanel.cpp" line="51"/>
        <source>T&amp;o:</source>
        <translation>&amp;Hasta:</translation>
    </message>
    <message>
        <location filename="../app/studio/CrimeFilterPanel.cpp" line="60"/>
        <source>First day counted (inclusive). Crimes without a readable date are left out while a bound is set</source>
        <translation>Primer día contado (incluido). Los delitos sin una fecha legible se excluyen mientras haya un límite</translation>
    </message>
    <message>
        <location filename="../app/studio/CrimeFilterPanel.cpp" line="61"/>
        <source>Last day counted (inclusive)</source>
        <translation>Último día contado (incluido)</translation>
    </message>
    <message>
        <location filename="../app/studio/CrimeFilterPanel.cpp" line="164"/>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <location filename="../app/studio/CrimeFilterPanel.cpp" line="169"/>
        <source>%1 (not in the data)</source>
        <translation>%1 (no está en los datos)</translation>
    </message>
    <message>
        <location filename="../app/studio/CrimeFilterPanel.cpp" line="190"/>
        <source>The crimes have no type field; a date range still applies when they have dates.</source>
        <translation>Los delitos no tienen campo de tipo; un intervalo de fechas se aplica igualmente si tienen fechas.</translation>
    </message>
    <message>
        <location filename="../app/studio/CrimeFilterPanel.cpp" line="196"/>
        <source>all types</source>
        <translation>todos los tipos</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/studio/CrimeFilterPanel.cpp" line="196"/>
        <source>%n type(s)</source>
        <translation>
            <numerusform>%n tipo</numerusform>
            <numerusform>%n tipos</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/studio/CrimeFilterPanel.cpp" line="198"/>
        <source>all types (none checked: a filter must keep at least one type)</source>
        <translation>todos los tipos (ninguno marcado: un filtro debe conservar al menos un tipo)</translation>
    </message>
    <message>
        <location filename="../app/studio/CrimeFilterPanel.cpp" line="199"/>
        <source>any date</source>
        <translation>cualquier fecha</translation>
    </message>
    <message>
        <location filename="../app/studio/CrimeFilterPanel.cpp" line="201"/>
        <source>%1 to %2</source>
        <translation>del %1 al %2</translation>
    </message>
    <message>
        <location filename="../app/studio/CrimeFilterPanel.cpp" line="203"/>
        <source>from %1</source>
        <translation>desde el %1</translation>
    </message>
    <message>
        <location filename="../app/studio/CrimeFilterPanel.cpp" line="205"/>
        <source>up to %1</source>
        <translation>hasta el %1</translation>
    </message>
    <message>
        <location filename="../app/studio/CrimeFilterPanel.cpp" line="206"/>
        <source>σ counts %1, %2.</source>
        <translation>σ cuenta %1, %2.</translation>
    </message>
</context>
<context>
    <name>patrol::studio::CsvImportDialog</name>
    <message>
        <location filename="../app/studio/CsvImportDialog.cpp" line="53"/>
        <source>Import Crimes from CSV — %1</source>
        <translation>Importar delitos desde CSV — %1</translation>
    </message>
    <message>
        <location filename="../app/studio/CsvImportDialog.cpp" line="62"/>
        <source>(none)</source>
        <translation>(ninguno)</translation>
    </message>
    <message>
        <location filename="../app/studio/CsvImportDialog.cpp" line="73"/>
        <source>Type a code or a name, e.g. 4326 or UTM zone 12N</source>
        <translation>Escriba un código o un nombre, p. ej. 4326 o UTM zone 12N</translation>
    </message>
    <message>
        <location filename="../app/studio/CsvImportDialog.cpp" line="82"/>
        <source>&amp;X / longitude column:</source>
        <translation>Columna &amp;X / longitud:</translation>
    </message>
    <message>
        <location filename="../app/studio/CsvImportDialog.cpp" line="83"/>
        <source>&amp;Y / latitude column:</source>
        <translation>Columna &amp;Y / latitud:</translation>
    </message>
    <message>
        <location filename="../app/studio/CsvImportDialog.cpp" line="84"/>
        <source>Coordinate &amp;reference system:</source>
        <translation>Sistema de &amp;referencia de coordenadas:</translation>
    </message>
    <message>
        <location filename="../app/studio/CsvImportDialog.cpp" line="85"/>
        <source>Crime &amp;type field:</source>
        <translation>Campo de &amp;tipo de delito:</translation>
    </message>
    <message>
        <location filename="../app/studio/CsvImportDialog.cpp" line="86"/>
        <source>&amp;Date field:</source>
        <translation>Campo de &amp;fecha:</translation>
    </message>
    <message>
        <location filename="../app/studio/CsvImportDialog.cpp" line="104"/>
        <source>Preview (first %1 of %2 rows):</source>
        <translation>Vista previa (primeras %1 de %2 filas):</translation>
    </message>
    <message>
        <location filename="../app/studio/CsvImportDialog.cpp" line="112"/>
        <source>&amp;Import</source>
        <translation>&amp;Importar</translation>
    </message>
    <message>
        <location filename="../app/studio/CsvImportDialog.cpp" line="160"/>
        <source>crimes file %1: cannot be read (%2)</source>
        <translation>archivo de delitos %1: no se puede leer (%2)</translation>
    </message>
    <message>
        <location filename="../app/studio/CsvImportDialog.cpp" line="168"/>
        <source>crimes file %1: it has no header row</source>
        <translation>archivo de delitos %1: no tiene fila de cabecera</translation>
    </message>
    <message>
        <location filename="../app/studio/CsvImportDialog.cpp" line="226"/>
        <source>x</source>
        <translation>x</translation>
    </message>
    <message>
        <location filename="../app/studio/CsvImportDialog.cpp" line="226"/>
        <source>y</source>
        <translation>y</translation>
    </message>
    <message>
        <location filename="../app/studio/CsvImportDialog.cpp" line="231"/>
        <source>the %1 coordinate (column “%2”) is empty</source>
        <translation>la coordenada %1 (columna “%2”) está vacía</translation>
    </message>
    <message>
        <location filename="../app/studio/CsvImportDialog.cpp" line="233"/>
        <source>the %1 coordinate (column “%2”) is “%3”, not a number</source>
        <translation>la coordenada %1 (columna “%2”) es “%3”, no un número</translation>
    </message>
    <message>
        <location filename="../app/studio/CsvImportDialog.cpp" line="250"/>
        <source>All %1 rows have numeric coordinates.</source>
        <translation>Las %1 filas tienen coordenadas numéricas.</translation>
    </message>
    <message>
        <location filename="../app/studio/CsvImportDialog.cpp" line="252"/>
        <source>%1 of %2 rows fail to parse; the first is row %3: %4.</source>
        <translation>%1 de %2 filas no se pueden leer; la primera es la fila %3: %4.</translation>
    </message>
    <message>
        <location filename="../app/studio/CsvImportDialog.cpp" line="254"/>
        <source>Choose the coordinate reference system.</source>
        <translation>Elija el sistema de referencia de coordenadas.</translation>
    </message>
</context>
<context>
    <name>patrol::studio::LayersDock</name>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="17"/>
        <source>Heat map (σ)</source>
        <translation>Mapa de calor (σ)</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="18"/>
        <source>Streets</source>
        <translation>Calles</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="19"/>
        <source>Graph edges</source>
        <translation>Aristas del grafo</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="20"/>
        <source>Crimes</source>
        <translation>Delitos</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="21"/>
        <source>Top-ψ cells</source>
        <translation>Celdas top-ψ</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="22"/>
        <source>Zones</source>
        <translation>Zonas</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="34"/>
        <source>Layers</source>
        <translation>Capas</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="50"/>
        <source>Opacity of the selected layer</source>
        <translation>Opacidad de la capa seleccionada</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="51"/>
        <source>&amp;Opacity:</source>
        <translation>&amp;Opacidad:</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="52"/>
        <source>&amp;Log scale</source>
        <translation>Escala &amp;logarítmica</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="53"/>
        <source>Colour the heat map by log(1 + σ)</source>
        <translation>Colorea el mapa de calor según log(1 + σ)</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="54"/>
        <source>Heat map:</source>
        <translation>Mapa de calor:</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="57"/>
        <source>How many cells of highest σ the top-ψ layer outlines</source>
        <translation>Cuántas celdas de mayor σ resalta la capa top-ψ</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="58"/>
        <source>Top &amp;ψ:</source>
        <translation>Top &amp;ψ:</translation>
    </message>
</context>
<context>
    <name>patrol::studio::MainWindow</name>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="93"/>
        <source>History</source>
        <translation>Historial</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="96"/>
        <source>&lt;opened project&gt;</source>
        <translation>&lt;proyecto abierto&gt;</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="123"/>
        <source>Move vertex %1</source>
        <translation>Mover el vértice %1</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="126"/>
        <source>Insert vertex %1</source>
        <translation>Insertar el vértice %1</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="146"/>
        <source>Grid build cancelled</source>
        <translation>Construcción de la cuadrícula cancelada</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="185"/>
        <source>&amp;File</source>
        <translation>&amp;Archivo</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="186"/>
        <source>&amp;New Project</source>
        <translation>&amp;Nuevo proyecto</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="187"/>
        <source>Start an empty project: then open streets and crimes, draw a zone and build the grid</source>
        <translation>Empezar un proyecto vacío: después abra calles y delitos, dibuje una zona y construya la cuadrícula</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="189"/>
        <source>&amp;Open Project…</source>
        <translation>&amp;Abrir proyecto…</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="191"/>
        <source>Open Project</source>
        <translation>Abrir proyecto</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="192"/>
        <location filename="../app/studio/MainWindow.cpp" line="199"/>
        <location filename="../app/studio/MainWindow.cpp" line="208"/>
        <location filename="../app/studio/MainWindow.cpp" line="515"/>
        <source>PatrolStudio projects (*.patrolproj)</source>
        <translation>Proyectos de PatrolStudio (*.patrolproj)</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="196"/>
        <source>&amp;Save Project</source>
        <translation>&amp;Guardar proyecto</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="199"/>
        <location filename="../app/studio/MainWindow.cpp" line="515"/>
        <source>Save Project</source>
        <translation>Guardar proyecto</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="206"/>
        <source>Save Project &amp;As…</source>
        <translation>Guardar proyecto &amp;como…</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="208"/>
        <source>Save Project As</source>
        <translation>Guardar proyecto como</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="212"/>
        <source>&amp;Export Map…</source>
        <translation>&amp;Exportar mapa…</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="212"/>
        <source>Ctrl+E</source>
        <translation>Ctrl+E</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="214"/>
        <source>Export Map</source>
        <translation>Exportar mapa</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="214"/>
        <source>PNG image (*.png);;SVG drawing (*.svg)</source>
        <translation>Imagen PNG (*.png);;Dibujo SVG (*.svg)</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="218"/>
        <source>&amp;Quit</source>
        <translation>&amp;Salir</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="220"/>
        <source>Open S&amp;treets…</source>
        <translation>Abrir &amp;calles…</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="220"/>
        <source>Ctrl+Alt+S</source>
        <translation>Ctrl+Alt+S</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="222"/>
        <source>Open Streets</source>
        <translation>Abrir calles</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="223"/>
        <source>Vector files (*.shp *.gpkg *.geojson *.json *.osm *.osm.bz2 *.pbf *.fgb *.kml *.gml);;All files (*)</source>
        <translation>Archivos vectoriales (*.shp *.gpkg *.geojson *.json *.osm *.osm.bz2 *.pbf *.fgb *.kml *.gml);;Todos los archivos (*)</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="227"/>
        <source>Open &amp;Crimes…</source>
        <translation>Abrir &amp;delitos…</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="227"/>
        <source>Ctrl+Alt+C</source>
        <translation>Ctrl+Alt+C</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="229"/>
        <source>Open Crimes</source>
        <translation>Abrir delitos</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="230"/>
        <source>Point layers and tables (*.shp *.gpkg *.geojson *.json *.csv *.tsv *.fgb *.kml *.gml);;All files (*)</source>
        <translation>Capas de puntos y tablas (*.shp *.gpkg *.geojson *.json *.csv *.tsv *.fgb *.kml *.gml);;Todos los archivos (*)</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="238"/>
        <source>Open &amp;Recent</source>
        <translation>Abrir &amp;reciente</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="250"/>
        <source>&amp;Edit</source>
        <translation>&amp;Editar</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="251"/>
        <source>&amp;Undo</source>
        <translation>&amp;Deshacer</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="255"/>
        <source>&amp;Redo</source>
        <translation>&amp;Rehacer</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="257"/>
        <location filename="../app/studio/MainWindow.cpp" line="268"/>
        <source>Ctrl+Shift+Z</source>
        <translation>Ctrl+Shift+Z</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="261"/>
        <source>&amp;View</source>
        <translation>&amp;Ver</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="262"/>
        <source>Zoom &amp;In</source>
        <translation>&amp;Acercar</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="264"/>
        <source>Zoom &amp;Out</source>
        <translation>A&amp;lejar</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="266"/>
        <source>Zoom to &amp;Extent</source>
        <translation>Ver &amp;todo</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="266"/>
        <source>Ctrl+Shift+F</source>
        <translation>Ctrl+Shift+F</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="268"/>
        <source>Zoom to &amp;Zone</source>
        <translation>Ver la &amp;zona</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="269"/>
        <source>Ctrl+Shift+J</source>
        <translation>Ctrl+Shift+J</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="271"/>
        <source>Zoom to &amp;Grid</source>
        <translation>Ver la &amp;cuadrícula</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="271"/>
        <source>Ctrl+Shift+G</source>
        <translation>Ctrl+Shift+G</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="275"/>
        <source>&amp;Pan</source>
        <translation>&amp;Desplazar</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="275"/>
        <source>P</source>
        <translation>P</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="281"/>
        <source>&amp;Panels</source>
        <translation>&amp;Paneles</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="284"/>
        <source>&amp;Zone</source>
        <translation>&amp;Zona</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="285"/>
        <source>&amp;Draw Zone</source>
        <translation>&amp;Dibujar zona</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="285"/>
        <source>Ctrl+D</source>
        <translation>Ctrl+D</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="286"/>
        <source>Click the vertices; double-click or Enter to finish, Esc to cancel, Backspace to remove the last vertex</source>
        <translation>Haga clic en los vértices; doble clic o Intro para terminar, Esc para cancelar, Retroceso para quitar el último vértice</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="289"/>
        <source>&amp;Edit Vertices</source>
        <translation>&amp;Editar vértices</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="289"/>
        <source>Ctrl+Shift+E</source>
        <translation>Ctrl+Shift+E</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="290"/>
        <source>Drag a vertex of the selected zone to move it; double-click an edge to insert one</source>
        <translation>Arrastre un vértice de la zona seleccionada para moverlo; doble clic en un lado para insertar uno</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="293"/>
        <source>&amp;Select Zone</source>
        <translation>&amp;Seleccionar zona</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="293"/>
        <source>S</source>
        <translation>S</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="294"/>
        <source>Click a zone to select it (the zone the grid is built for); Delete removes it; drag to pan</source>
        <translation>Haga clic en una zona para seleccionarla (la zona para la que se construye la cuadrícula); Supr la elimina; arrastre para desplazar</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="302"/>
        <source>&amp;Rename Zone…</source>
        <translation>&amp;Renombrar zona…</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="302"/>
        <source>F2</source>
        <translation>F2</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="308"/>
        <source>Rename Zone</source>
        <translation>Renombrar zona</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="308"/>
        <source>Name:</source>
        <translation>Nombre:</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="312"/>
        <source>De&amp;lete Zone</source>
        <translation>&amp;Borrar zona</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="312"/>
        <source>Ctrl+Del</source>
        <translation>Ctrl+Del</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="314"/>
        <source>Ctrl+Shift+I</source>
        <translation>Ctrl+Shift+I</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="317"/>
        <source>Import Zone</source>
        <translation>Importar zona</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="318"/>
        <source>Polygon layers (*.geojson *.json *.gpkg *.shp *.fgb *.kml);;All files (*)</source>
        <translation>Capas de polígonos (*.geojson *.json *.gpkg *.shp *.fgb *.kml);;Todos los archivos (*)</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="344"/>
        <source>&amp;Grid</source>
        <translation>&amp;Cuadrícula</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="345"/>
        <source>&amp;Build Grid</source>
        <translation>&amp;Construir cuadrícula</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="345"/>
        <source>Ctrl+B</source>
        <translation>Ctrl+B</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="347"/>
        <source>&amp;Cancel Build</source>
        <translation>Ca&amp;ncelar construcción</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="347"/>
        <source>Ctrl+.</source>
        <translation>Ctrl+.</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="350"/>
        <source>E&amp;xport Grid…</source>
        <translation>E&amp;xportar cuadrícula…</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="350"/>
        <source>Ctrl+Shift+X</source>
        <translation>Ctrl+Shift+X</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="352"/>
        <source>Export Grid</source>
        <translation>Exportar cuadrícula</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="353"/>
        <source>GeoPackage (*.gpkg);;Cell table (*.jsonl);;Statistics CSV (*.csv);;Statistics JSON (*.json)</source>
        <translation>GeoPackage (*.gpkg);;Tabla de celdas (*.jsonl);;Estadísticas CSV (*.csv);;Estadísticas JSON (*.json)</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="361"/>
        <source>&amp;Language</source>
        <translation>&amp;Idioma</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="364"/>
        <source>System default</source>
        <translation>Predeterminado del sistema</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="373"/>
        <source>The language changes the next time PatrolStudio starts</source>
        <translation>El idioma cambiará la próxima vez que se inicie PatrolStudio</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="377"/>
        <source>&amp;Help</source>
        <translation>A&amp;yuda</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="378"/>
        <source>&amp;About PatrolStudio</source>
        <translation>&amp;Acerca de PatrolStudio</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="380"/>
        <source>About PatrolStudio</source>
        <translation>Acerca de PatrolStudio</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="381"/>
        <source>&lt;b&gt;PatrolStudio %1&lt;/b&gt;&lt;p&gt;Plans police patrol routes with cooperative multi-agent reinforcement learning (after Palma-Borda et al., “Cooperative Patrol Routing”).&lt;/p&gt;</source>
        <translation>&lt;b&gt;PatrolStudio %1&lt;/b&gt;&lt;p&gt;Planifica rutas de patrulla policial con aprendizaje por refuerzo multiagente cooperativo (según Palma-Borda et al., «Cooperative Patrol Routing»).&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="387"/>
        <source>Main</source>
        <translation>Principal</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="438"/>
        <source>Recover Project</source>
        <translation>Recuperar proyecto</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="439"/>
        <source>PatrolStudio did not close normally while “%1” had unsaved changes.
Recover them from the autosave of %2?</source>
        <translation>PatrolStudio no se cerró con normalidad cuando «%1» tenía cambios sin guardar.
¿Recuperarlos del autoguardado de %2?</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="475"/>
        <location filename="../app/studio/MainWindow.cpp" line="935"/>
        <source>Zone %1</source>
        <translation>Zona %1</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="499"/>
        <source>New project: open streets and crimes (File menu), draw a zone, then build the grid</source>
        <translation>Proyecto nuevo: abra calles y delitos (menú Archivo), dibuje una zona y construya la cuadrícula</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="507"/>
        <source>Save the changes to the project first?</source>
        <translation>¿Guardar antes los cambios del proyecto?</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="534"/>
        <source>Saved %1</source>
        <translation>Guardado %1</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="547"/>
        <source>PatrolStudio map</source>
        <translation>Mapa de PatrolStudio</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="550"/>
        <source>map export %1: the file cannot be written</source>
        <translation>exportación del mapa %1: no se puede escribir el archivo</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="564"/>
        <source>map export %1: the file cannot be written (use .png or .svg)</source>
        <translation>exportación del mapa %1: no se puede escribir el archivo (use .png o .svg)</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="568"/>
        <location filename="../app/studio/MainWindow.cpp" line="788"/>
        <source>Exported %1</source>
        <translation>Exportado %1</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="575"/>
        <source>Build grid: the project has no zone; draw or import one first</source>
        <translation>Construir cuadrícula: el proyecto no tiene ninguna zona; dibuje o importe una primero</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="579"/>
        <source>Building the grid…</source>
        <translation>Construyendo la cuadrícula…</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/studio/MainWindow.cpp" line="622"/>
        <source>%n street(s), %1 crimes — draw a zone (Ctrl+D), then build the grid (Ctrl+B)</source>
        <translation>
            <numerusform>%n calle, %1 delitos — dibuje una zona (Ctrl+D) y construya la cuadrícula (Ctrl+B)</numerusform>
            <numerusform>%n calles, %1 delitos — dibuje una zona (Ctrl+D) y construya la cuadrícula (Ctrl+B)</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="639"/>
        <source>M %1 · zone nodes %2 · aux %3 · edges %4 · %5 km² · crimes kept %6, dropped %7</source>
        <translation>M %1 · nodos de zona %2 · aux %3 · aristas %4 · %5 km² · delitos conservados %6, descartados %7</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="656"/>
        <source>E %1  N %2 m</source>
        <translation>E %1  N %2 m</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="672"/>
        <source>1 : %1</source>
        <translation>1 : %1</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="929"/>
        <source>Draw zone: open the streets first (File &gt; Open Streets), so that the studio knows where and in which CRS to draw</source>
        <translation>Dibujar zona: abra primero las calles (Archivo &gt; Abrir calles), para que el estudio sepa dónde y en qué SRC dibujar</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/studio/MainWindow.cpp" line="988"/>
        <source>Import %n zone(s)</source>
        <translation>
            <numerusform>Importar %n zona</numerusform>
            <numerusform>Importar %n zonas</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="1025"/>
        <source>Open %1: %2</source>
        <translation>Abrir %1: %2</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="1029"/>
        <source>Open %1: the file %2 has no layer</source>
        <translation>Abrir %1: el archivo %2 no tiene ninguna capa</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="1042"/>
        <source>Open %1: the file %2 has no layer of that geometry</source>
        <translation>Abrir %1: el archivo %2 no tiene ninguna capa de esa geometría</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="1051"/>
        <source>Open streets: the file %1 does not exist</source>
        <translation>Abrir calles: el archivo %1 no existe</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="1071"/>
        <source>Open crimes: the file %1 does not exist</source>
        <translation>Abrir delitos: el archivo %1 no existe</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="1111"/>
        <source>Dropped file: %1</source>
        <translation>Archivo soltado: %1</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="1126"/>
        <source>dropped file</source>
        <translation>archivo soltado</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="1146"/>
        <source>Dropped file %1: no line, point or polygon layer</source>
        <translation>Archivo soltado %1: no tiene capa de líneas, puntos ni polígonos</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="1169"/>
        <source>Reading the streets and crimes…</source>
        <translation>Leyendo las calles y los delitos…</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="507"/>
        <location filename="../app/studio/MainWindow.cpp" line="680"/>
        <source>PatrolStudio</source>
        <translation>PatrolStudio</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="314"/>
        <source>&amp;Import Zones…</source>
        <translation>&amp;Importar zonas…</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="315"/>
        <source>Add zones from a polygon layer (police beats, districts), named by an attribute</source>
        <translation>Añadir zonas desde una capa de polígonos (sectores policiales, distritos), con el nombre de un atributo</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="321"/>
        <source>zones</source>
        <translation>zonas</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="725"/>
        <source>Untitled</source>
        <translation>Sin título</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="727"/>
        <source>%1%2 — PatrolStudio</source>
        <translation>%1%2 — PatrolStudio</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="737"/>
        <source>The %1 file %2 is missing</source>
        <translation>Falta el archivo de %1 %2</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="740"/>
        <source>Locate the %1 file %2</source>
        <translation>Localice el archivo de %1 %2</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="747"/>
        <location filename="../app/studio/MainWindow.cpp" line="1056"/>
        <source>streets</source>
        <translation>calles</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="748"/>
        <location filename="../app/studio/MainWindow.cpp" line="1077"/>
        <source>crimes</source>
        <translation>delitos</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="751"/>
        <source>zone %1</source>
        <translation>zona %1</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="771"/>
        <source>Export grid: there is no grid yet; build one first</source>
        <translation>Exportar cuadrícula: aún no hay cuadrícula; construya una primero</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="776"/>
        <source>Export grid %1: the file name must end in .gpkg, .jsonl, .csv or .json</source>
        <translation>Exportar cuadrícula %1: el nombre del archivo debe terminar en .gpkg, .jsonl, .csv o .json</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="854"/>
        <source>Autosave failed: %1</source>
        <translation>Falló el autoguardado: %1</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="884"/>
        <source>&amp;%1 %2</source>
        <translation>&amp;%1 %2</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="965"/>
        <location filename="../app/studio/MainWindow.cpp" line="984"/>
        <source>Import zone: the file %1 does not exist</source>
        <translation>Importar zona: el archivo %1 no existe</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="1009"/>
        <source>Rename zone to “%1”</source>
        <translation>Renombrar la zona a «%1»</translation>
    </message>
</context>
<context>
    <name>patrol::studio::OpenLayerDialog</name>
    <message>
        <location filename="../app/studio/OpenLayerDialog.cpp" line="18"/>
        <source>Choose a Layer</source>
        <translation>Elegir una capa</translation>
    </message>
    <message>
        <location filename="../app/studio/OpenLayerDialog.cpp" line="20"/>
        <source>“%1” holds several layers. Choose one:</source>
        <translation>“%1” contiene varias capas. Elija una:</translation>
    </message>
    <message>
        <location filename="../app/studio/OpenLayerDialog.cpp" line="24"/>
        <source>Layer</source>
        <translation>Capa</translation>
    </message>
    <message>
        <location filename="../app/studio/OpenLayerDialog.cpp" line="24"/>
        <source>Geometry</source>
        <translation>Geometría</translation>
    </message>
    <message>
        <location filename="../app/studio/OpenLayerDialog.cpp" line="24"/>
        <source>Features</source>
        <translation>Entidades</translation>
    </message>
    <message>
        <location filename="../app/studio/OpenLayerDialog.cpp" line="24"/>
        <source>CRS</source>
        <translation>SRC</translation>
    </message>
    <message>
        <location filename="../app/studio/OpenLayerDialog.cpp" line="29"/>
        <source>unknown</source>
        <translation>desconocido</translation>
    </message>
    <message>
        <location filename="../app/studio/OpenLayerDialog.cpp" line="30"/>
        <source>none</source>
        <translation>ninguno</translation>
    </message>
</context>
<context>
    <name>patrol::studio::RemoveZoneCommand</name>
    <message>
        <location filename="../app/studio/RemoveZoneCommand.cpp" line="10"/>
        <source>Delete zone “%1”</source>
        <translation>Borrar la zona «%1»</translation>
    </message>
</context>
<context>
    <name>patrol::studio::ScenarioDock</name>
    <message>
        <location filename="../app/studio/ScenarioDock.cpp" line="16"/>
        <source>Scenario</source>
        <translation>Escenario</translation>
    </message>
    <message>
        <location filename="../app/studio/ScenarioDock.cpp" line="23"/>
        <source>&amp;Zone:</source>
        <translation>&amp;Zona:</translation>
    </message>
    <message>
        <location filename="../app/studio/ScenarioDock.cpp" line="27"/>
        <location filename="../app/studio/ScenarioDock.cpp" line="33"/>
        <source> m</source>
        <translation> m</translation>
    </message>
    <message>
        <location filename="../app/studio/ScenarioDock.cpp" line="28"/>
        <source>Side s of a grid cell, 5 to 1000 m</source>
        <translation>Lado s de una celda de la cuadrícula, de 5 a 1000 m</translation>
    </message>
    <message>
        <location filename="../app/studio/ScenarioDock.cpp" line="29"/>
        <source>&amp;Cell size:</source>
        <translation>Tamaño de &amp;celda:</translation>
    </message>
    <message>
        <location filename="../app/studio/ScenarioDock.cpp" line="34"/>
        <source>Crimes farther than D from every street are dropped; 0 counts the raw points</source>
        <translation>Se descartan los delitos a más de D de toda calle; 0 cuenta los puntos sin ajustar</translation>
    </message>
    <message>
        <location filename="../app/studio/ScenarioDock.cpp" line="35"/>
        <source>&amp;Snap distance:</source>
        <translation>Distancia de &amp;ajuste:</translation>
    </message>
    <message>
        <location filename="../app/studio/ScenarioDock.cpp" line="38"/>
        <source>Shift length T: the steps of one patrol episode</source>
        <translation>Duración del turno T: los pasos de un episodio de patrulla</translation>
    </message>
    <message>
        <location filename="../app/studio/ScenarioDock.cpp" line="39"/>
        <source>S&amp;teps:</source>
        <translation>&amp;Pasos:</translation>
    </message>
    <message>
        <location filename="../app/studio/ScenarioDock.cpp" line="41"/>
        <source>Crime filter</source>
        <translation>Filtro de delitos</translation>
    </message>
    <message>
        <location filename="../app/studio/ScenarioDock.cpp" line="46"/>
        <source>&amp;Build grid</source>
        <translation>&amp;Construir cuadrícula</translation>
    </message>
</context>
<context>
    <name>patrol::studio::StatisticsDock</name>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="12"/>
        <source>Statistics</source>
        <translation>Estadísticas</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="18"/>
        <source>Quantity</source>
        <translation>Magnitud</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="18"/>
        <source>Value</source>
        <translation>Valor</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="47"/>
        <source>Working CRS</source>
        <translation>SRC de trabajo</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="48"/>
        <source>Extension</source>
        <translation>Extensión</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="48"/>
        <source>%1 km²</source>
        <translation>%1 km²</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="49"/>
        <source>Crime density</source>
        <translation>Densidad de delitos</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="49"/>
        <source>%1 per km²</source>
        <translation>%1 por km²</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="50"/>
        <source>Nodes (M)</source>
        <translation>Nodos (M)</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="51"/>
        <source>Edges</source>
        <translation>Aristas</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="52"/>
        <source>Zone nodes</source>
        <translation>Nodos de zona</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="53"/>
        <source>Auxiliary nodes</source>
        <translation>Nodos auxiliares</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="54"/>
        <source>Walkable cells (map)</source>
        <translation>Celdas transitables (mapa)</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="55"/>
        <source>Box (rows × cols)</source>
        <translation>Caja (filas × columnas)</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="55"/>
        <source>%1 × %2</source>
        <translation>%1 × %2</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="56"/>
        <source>Crime points</source>
        <translation>Puntos de delito</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="57"/>
        <source>Crimes kept</source>
        <translation>Delitos conservados</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="58"/>
        <source>Crimes in zone nodes</source>
        <translation>Delitos en nodos de zona</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="59"/>
        <source>Dropped: too far from a street</source>
        <translation>Descartados: demasiado lejos de una calle</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="60"/>
        <source>Dropped: outside the kept cells</source>
        <translation>Descartados: fuera de las celdas conservadas</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="61"/>
        <source>Left out by the crime filter</source>
        <translation>Excluidos por el filtro de delitos</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="62"/>
        <source>Median snap distance</source>
        <translation>Mediana de la distancia de ajuste</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="62"/>
        <location filename="../app/studio/StatisticsDock.cpp" line="63"/>
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="63"/>
        <source>Maximum snap distance</source>
        <translation>Distancia de ajuste máxima</translation>
    </message>
</context>
<context>
    <name>patrol::studio::ZoneImportDialog</name>
    <message>
        <location filename="../app/studio/ZoneImportDialog.cpp" line="22"/>
        <source>Import Zones — %1</source>
        <translation>Importar zonas — %1</translation>
    </message>
    <message>
        <location filename="../app/studio/ZoneImportDialog.cpp" line="27"/>
        <source>&amp;Name zones by:</source>
        <translation>&amp;Nombrar las zonas por:</translation>
    </message>
    <message>
        <location filename="../app/studio/ZoneImportDialog.cpp" line="31"/>
        <source>Zone</source>
        <translation>Zona</translation>
    </message>
    <message>
        <location filename="../app/studio/ZoneImportDialog.cpp" line="31"/>
        <source>Area</source>
        <translation>Área</translation>
    </message>
    <message>
        <location filename="../app/studio/ZoneImportDialog.cpp" line="31"/>
        <source>Parts</source>
        <translation>Partes</translation>
    </message>
    <message>
        <location filename="../app/studio/ZoneImportDialog.cpp" line="35"/>
        <source>All</source>
        <translation>Todas</translation>
    </message>
    <message>
        <location filename="../app/studio/ZoneImportDialog.cpp" line="36"/>
        <source>None</source>
        <translation>Ninguna</translation>
    </message>
    <message>
        <location filename="../app/studio/ZoneImportDialog.cpp" line="97"/>
        <source>(no value)</source>
        <translation>(sin valor)</translation>
    </message>
    <message>
        <location filename="../app/studio/ZoneImportDialog.cpp" line="99"/>
        <source>%1 km²</source>
        <translation>%1 km²</translation>
    </message>
    <message>
        <location filename="../app/studio/ZoneImportDialog.cpp" line="99"/>
        <source>unknown</source>
        <translation>desconocida</translation>
    </message>
    <message>
        <location filename="../app/studio/ZoneImportDialog.cpp" line="105"/>
        <source>Another polygon has the same name under “%1”; choose an attribute whose values are unique</source>
        <translation>Otro polígono tiene el mismo nombre en “%1”; elija un atributo con valores únicos</translation>
    </message>
    <message>
        <location filename="../app/studio/ZoneImportDialog.cpp" line="108"/>
        <source>This zone has %1 separate parts; a patrol zone must be one polygon</source>
        <translation>Esta zona tiene %1 partes separadas; una zona de patrulla debe ser un solo polígono</translation>
    </message>
    <message>
        <location filename="../app/studio/ZoneImportDialog.cpp" line="117"/>
        <source>%1 polygons have a missing or repeated “%2” and cannot be told apart.</source>
        <translation>%1 polígonos tienen “%2” vacío o repetido y no se pueden distinguir.</translation>
    </message>
    <message>
        <location filename="../app/studio/ZoneImportDialog.cpp" line="119"/>
        <source>%1 polygons have several parts and are skipped.</source>
        <translation>%1 polígonos tienen varias partes y se omiten.</translation>
    </message>
    <message>
        <location filename="../app/studio/ZoneImportDialog.cpp" line="121"/>
        <source>%1 features without a polygon are not listed.</source>
        <translation>%1 entidades sin polígono no se muestran.</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/studio/ZoneImportDialog.cpp" line="131"/>
        <source>&amp;Import %n zone(s)</source>
        <translation>
            <numerusform>&amp;Importar %n zona</numerusform>
            <numerusform>&amp;Importar %n zonas</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>patrol::studio::ZoneListModel</name>
    <message>
        <location filename="../app/studio/ZoneListModel.cpp" line="32"/>
        <source>From %1</source>
        <translation>De %1</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/studio/ZoneListModel.cpp" line="32"/>
        <source>Drawn, %n vertices</source>
        <translation>
            <numerusform>Dibujada, %n vértice</numerusform>
            <numerusform>Dibujada, %n vértices</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/studio/ZoneListModel.cpp" line="104"/>
        <source>zone &quot;%1&quot;: a vertex lies outside the working CRS&apos;s area and cannot be converted to longitude/latitude</source>
        <translation>zona «%1»: un vértice está fuera del área del SRC de trabajo y no se puede convertir a longitud/latitud</translation>
    </message>
</context>
</TS>
