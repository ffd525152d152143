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
    <name>patrol::studio::ComparisonTableModel</name>
    <message>
        <location filename="../app/studio/ComparisonTableModel.cpp" line="56"/>
        <source>best</source>
        <translation>mejor</translation>
    </message>
    <message>
        <location filename="../app/studio/ComparisonTableModel.cpp" line="58"/>
        <source>random</source>
        <translation>aleatorio</translation>
    </message>
    <message>
        <location filename="../app/studio/ComparisonTableModel.cpp" line="60"/>
        <source>hybrid</source>
        <translation>híbrido</translation>
    </message>
    <message>
        <location filename="../app/studio/ComparisonTableModel.cpp" line="71"/>
        <source>n/a: Top_%1 is empty</source>
        <translation>n/d: Top_%1 está vacío</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/studio/ComparisonTableModel.cpp" line="73"/>
        <source>mean %1, sd %2, min %3, max %4 over %n episode(s)</source>
        <translation>
            <numerusform>media %1, desv. %2, mín. %3, máx. %4 en %n episodio</numerusform>
            <numerusform>media %1, desv. %2, mín. %3, máx. %4 en %n episodios</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/studio/ComparisonTableModel.cpp" line="81"/>
        <location filename="../app/studio/ComparisonTableModel.cpp" line="82"/>
        <source>Greedy</source>
        <translation>Voraz</translation>
    </message>
    <message>
        <location filename="../app/studio/ComparisonTableModel.cpp" line="90"/>
        <source>n/a</source>
        <translation>n/d</translation>
    </message>
    <message>
        <location filename="../app/studio/ComparisonTableModel.cpp" line="123"/>
        <source>Entropy of the visits over the zone cells (higher: less predictable routes)</source>
        <translation>Entropía de las visitas sobre las celdas de la zona (mayor: rutas menos predecibles)</translation>
    </message>
    <message>
        <location filename="../app/studio/ComparisonTableModel.cpp" line="145"/>
        <source>Method</source>
        <translation>Método</translation>
    </message>
    <message>
        <location filename="../app/studio/ComparisonTableModel.cpp" line="146"/>
        <source>LoS</source>
        <translation>LoS</translation>
    </message>
    <message>
        <location filename="../app/studio/ComparisonTableModel.cpp" line="147"/>
        <source>Start</source>
        <translation>Inicio</translation>
    </message>
    <message>
        <location filename="../app/studio/ComparisonTableModel.cpp" line="148"/>
        <source>N</source>
        <translation>N</translation>
    </message>
    <message>
        <location filename="../app/studio/ComparisonTableModel.cpp" line="149"/>
        <source>Entropy</source>
        <translation>Entropía</translation>
    </message>
    <message>
        <location filename="../app/studio/ComparisonTableModel.cpp" line="155"/>
        <source>Greedy baseline or trained policy</source>
        <translation>Referencia voraz o política entrenada</translation>
    </message>
    <message>
        <location filename="../app/studio/ComparisonTableModel.cpp" line="156"/>
        <source>Line of sight L of the policy (the greedy always sees L = 6)</source>
        <translation>Línea de visión L de la política (la voraz siempre ve L = 6)</translation>
    </message>
    <message>
        <location filename="../app/studio/ComparisonTableModel.cpp" line="157"/>
        <source>Start positions of the patrols</source>
        <translation>Posiciones iniciales de las patrullas</translation>
    </message>
    <message>
        <location filename="../app/studio/ComparisonTableModel.cpp" line="158"/>
        <source>Number of patrols</source>
        <translation>Número de patrullas</translation>
    </message>
    <message>
        <location filename="../app/studio/ComparisonTableModel.cpp" line="159"/>
        <source>Entropy of the routes, to 2 decimals</source>
        <translation>Entropía de las rutas, con 2 decimales</translation>
    </message>
    <message>
        <location filename="../app/studio/ComparisonTableModel.cpp" line="161"/>
        <source>Coverage index: share of the top %1 % crime cells visited, to 3 decimals</source>
        <translation>Índice de cobertura: fracción visitada del %1 % de celdas con más delitos, con 3 decimales</translation>
    </message>
</context>
<context>
    <name>patrol::studio::CrimeFilterPanel</name>
    <message>
        <location filename="../app/studio/CrimeFilterPanel.cpp" line="36"/>
        <source>Crime &amp;types:</source>
        <translation>&amp;Tipos de delito:</translation>
    </message>
    <message>
        <location filename="../app/studio/CrimeFilterPanel.cpp" line="43"/>
        <source>σ counts only the checked types; uncheck a type to leave it out</source>
        <translation>σ cuenta solo los tipos marcados; desmarque un tipo para excluirlo</translation>
    </message>
    <message>
        <location filename="../app/studio/CrimeFilterPanel.cpp" line="47"/>
        <source>All</source>
        <translation>Todos</translation>
    </message>
    <message>
        <location filename="../app/studio/CrimeFilterPanel.cpp" line="48"/>
        <source>None</source>
        <translation>Ninguno</translation>
    </message>
    <message>
        <location filename="../app/studio/CrimeFilterPanel.cpp" line="55"/>
        <source>&amp;From:</source>
        <translation>&amp;Desde:</translation>
    </message>
    <message>
        <location filename="../app/studio/CrimeFilterPanel.cpp" line="56"/>
        <source>T&amp;o:</source>
        <translation>&amp;Hasta:</translation>
    </message>
    <message>
        <location filename="../app/studio/CrimeFilterPanel.cpp" line="65"/>
        <source>First day counted (inclusive). Crimes without a readable date are left out while a bound is set</source>
        <translation>Primer día contado (incluido). Los delitos sin una fecha legible se excluyen mientras haya un límite</translation>
    </message>
    <message>
        <location filename="../app/studio/CrimeFilterPanel.cpp" line="66"/>
        <source>Last day counted (inclusive)</source>
        <translation>Último día contado (incluido)</translation>
    </message>
    <message>
        <location filename="../app/studio/CrimeFilterPanel.cpp" line="170"/>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <location filename="../app/studio/CrimeFilterPanel.cpp" line="175"/>
        <source>%1 (not in the data)</source>
        <translation>%1 (no está en los datos)</translation>
    </message>
    <message>
        <location filename="../app/studio/CrimeFilterPanel.cpp" line="196"/>
        <source>The crimes have no type field; a date range still applies when they have dates.</source>
        <translation>Los delitos no tienen campo de tipo; un intervalo de fechas se aplica igualmente si tienen fechas.</translation>
    </message>
    <message>
        <location filename="../app/studio/CrimeFilterPanel.cpp" line="202"/>
        <source>all types</source>
        <translation>todos los tipos</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/studio/CrimeFilterPanel.cpp" line="202"/>
        <source>%n type(s)</source>
        <translation>
            <numerusform>%n tipo</numerusform>
            <numerusform>%n tipos</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/studio/CrimeFilterPanel.cpp" line="204"/>
        <source>all types (none checked: a filter must keep at least one type)</source>
        <translation>todos los tipos (ninguno marcado: un filtro debe conservar al menos un tipo)</translation>
    </message>
    <message>
        <location filename="../app/studio/CrimeFilterPanel.cpp" line="205"/>
        <source>any date</source>
        <translation>cualquier fecha</translation>
    </message>
    <message>
        <location filename="../app/studio/CrimeFilterPanel.cpp" line="207"/>
        <source>%1 to %2</source>
        <translation>del %1 al %2</translation>
    </message>
    <message>
        <location filename="../app/studio/CrimeFilterPanel.cpp" line="209"/>
        <source>from %1</source>
        <translation>desde el %1</translation>
    </message>
    <message>
        <location filename="../app/studio/CrimeFilterPanel.cpp" line="211"/>
        <source>up to %1</source>
        <translation>hasta el %1</translation>
    </message>
    <message>
        <location filename="../app/studio/CrimeFilterPanel.cpp" line="212"/>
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
    <name>patrol::studio::EvaluationDock</name>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="47"/>
        <source>Evaluation</source>
        <translation>Evaluación</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="59"/>
        <source>Episodes S per evaluation (the greedy from the best start is deterministic and runs once)</source>
        <translation>Episodios S por evaluación (la voraz desde el mejor inicio es determinista y se ejecuta una vez)</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="60"/>
        <source>&amp;Episodes:</source>
        <translation>&amp;Episodios:</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="63"/>
        <source>best</source>
        <translation>mejor</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="64"/>
        <source>random</source>
        <translation>aleatorio</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="65"/>
        <source>both</source>
        <translation>ambos</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="66"/>
        <source>Start positions: the N highest-σ cells, random cells, or one row of each</source>
        <translation>Posiciones iniciales: las N celdas de mayor σ, celdas aleatorias, o una fila de cada una</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="67"/>
        <source>&amp;Start:</source>
        <translation>&amp;Inicio:</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="72"/>
        <source>Number of patrols N</source>
        <translation>Número de patrullas N</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="73"/>
        <source>&amp;Patrols (N):</source>
        <translation>&amp;Patrullas (N):</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="78"/>
        <source>Line of sight L of the trained policy (the greedy always sees L = 6)</source>
        <translation>Línea de visión L de la política entrenada (la voraz siempre ve L = 6)</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="79"/>
        <source>&amp;Line of sight (L):</source>
        <translation>&amp;Línea de visión (L):</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="83"/>
        <source>greedy only</source>
        <translation>solo voraz</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="84"/>
        <source>Folder of a trained run (patrol train --out); empty: the greedy baseline only</source>
        <translation>Carpeta de un entrenamiento (patrol train --out); vacía: solo la referencia voraz</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="86"/>
        <source>Browse…</source>
        <translation>Examinar…</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="89"/>
        <source>&amp;Trained run:</source>
        <translation>En&amp;trenamiento:</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="95"/>
        <source>E&amp;valuate</source>
        <translation>E&amp;valuar</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="97"/>
        <source>Cancel</source>
        <translation>Cancelar</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="99"/>
        <source>Clear</source>
        <translation>Vaciar</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="100"/>
        <source>Remove every row of the comparison table</source>
        <translation>Quitar todas las filas de la tabla comparativa</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="123"/>
        <source>Coverage index W</source>
        <translation>Índice de cobertura W</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="136"/>
        <source>Export:</source>
        <translation>Exportar:</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="138"/>
        <source>CSV…</source>
        <translation>CSV…</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="139"/>
        <source>Markdown…</source>
        <translation>Markdown…</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="140"/>
        <source>LaTeX…</source>
        <translation>LaTeX…</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="215"/>
        <source>Evaluating…</source>
        <translation>Evaluando…</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="312"/>
        <source>Evaluation cancelled</source>
        <translation>Evaluación cancelada</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="317"/>
        <source>Evaluation failed: %1</source>
        <translation>La evaluación falló: %1</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/studio/EvaluationDock.cpp" line="323"/>
        <source>%n row(s) added</source>
        <translation>
            <numerusform>%n fila añadida</numerusform>
            <numerusform>%n filas añadidas</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="331"/>
        <source>Trained run folder</source>
        <translation>Carpeta del entrenamiento</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="340"/>
        <source>The comparison table is empty: evaluate first</source>
        <translation>La tabla comparativa está vacía: evalúe primero</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="349"/>
        <source>Exported to %1</source>
        <translation>Exportado a %1</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="360"/>
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="364"/>
        <source>Markdown (*.md)</source>
        <translation>Markdown (*.md)</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="368"/>
        <source>LaTeX (*.tex)</source>
        <translation>LaTeX (*.tex)</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="372"/>
        <location filename="../app/studio/EvaluationDock.cpp" line="378"/>
        <source>Export comparison table</source>
        <translation>Exportar tabla comparativa</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="397"/>
        <source>%1, %2, N=%3</source>
        <translation>%1, %2, N=%3</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="398"/>
        <source>%1 L=%2, %3, N=%4</source>
        <translation>%1 L=%2, %3, N=%4</translation>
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
        <location filename="../app/studio/MainWindow.cpp" line="118"/>
        <source>History</source>
        <translation>Historial</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="121"/>
        <source>&lt;opened project&gt;</source>
        <translation>&lt;proyecto abierto&gt;</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="148"/>
        <source>Move vertex %1</source>
        <translation>Mover el vértice %1</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="151"/>
        <source>Insert vertex %1</source>
        <translation>Insertar el vértice %1</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="171"/>
        <source>Grid build cancelled</source>
        <translation>Construcción de la cuadrícula cancelada</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="212"/>
        <source>&amp;File</source>
        <translation>&amp;Archivo</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="213"/>
        <source>&amp;New Project</source>
        <translation>&amp;Nuevo proyecto</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="214"/>
        <source>Start an empty project: then open streets and crimes, draw a zone and build the grid</source>
        <translation>Empezar un proyecto vacío: después abra calles y delitos, dibuje una zona y construya la cuadrícula</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="216"/>
        <source>&amp;Open Project…</source>
        <translation>&amp;Abrir proyecto…</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="218"/>
        <source>Open Project</source>
        <translation>Abrir proyecto</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="219"/>
        <location filename="../app/studio/MainWindow.cpp" line="226"/>
        <location filename="../app/studio/MainWindow.cpp" line="235"/>
        <location filename="../app/studio/MainWindow.cpp" line="546"/>
        <source>PatrolStudio projects (*.patrolproj)</source>
        <translation>Proyectos de PatrolStudio (*.patrolproj)</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="223"/>
        <source>&amp;Save Project</source>
        <translation>&amp;Guardar proyecto</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="226"/>
        <location filename="../app/studio/MainWindow.cpp" line="546"/>
        <source>Save Project</source>
        <translation>Guardar proyecto</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="233"/>
        <source>Save Project &amp;As…</source>
        <translation>Guardar proyecto &amp;como…</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="235"/>
        <source>Save Project As</source>
        <translation>Guardar proyecto como</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="239"/>
        <source>&amp;Export Map…</source>
        <translation>&amp;Exportar mapa…</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="239"/>
        <source>Ctrl+E</source>
        <translation>Ctrl+E</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="241"/>
        <source>Export Map</source>
        <translation>Exportar mapa</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="241"/>
        <source>PNG image (*.png);;SVG drawing (*.svg)</source>
        <translation>Imagen PNG (*.png);;Dibujo SVG (*.svg)</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="245"/>
        <source>&amp;Quit</source>
        <translation>&amp;Salir</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="247"/>
        <source>Open S&amp;treets…</source>
        <translation>Abrir &amp;calles…</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="247"/>
        <source>Ctrl+Alt+S</source>
        <translation>Ctrl+Alt+S</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="249"/>
        <source>Open Streets</source>
        <translation>Abrir calles</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="250"/>
        <source>Vector files (*.shp *.gpkg *.geojson *.json *.osm *.osm.bz2 *.pbf *.fgb *.kml *.gml);;All files (*)</source>
        <translation>Archivos vectoriales (*.shp *.gpkg *.geojson *.json *.osm *.osm.bz2 *.pbf *.fgb *.kml *.gml);;Todos los archivos (*)</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="254"/>
        <source>Open &amp;Crimes…</source>
        <translation>Abrir &amp;delitos…</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="254"/>
        <source>Ctrl+Alt+C</source>
        <translation>Ctrl+Alt+C</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="256"/>
        <source>Open Crimes</source>
        <translation>Abrir delitos</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="257"/>
        <source>Point layers and tables (*.shp *.gpkg *.geojson *.json *.csv *.tsv *.fgb *.kml *.gml);;All files (*)</source>
        <translation>Capas de puntos y tablas (*.shp *.gpkg *.geojson *.json *.csv *.tsv *.fgb *.kml *.gml);;Todos los archivos (*)</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="265"/>
        <source>Open &amp;Recent</source>
        <translation>Abrir &amp;reciente</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="277"/>
        <source>&amp;Edit</source>
        <translation>&amp;Editar</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="278"/>
        <source>&amp;Undo</source>
        <translation>&amp;Deshacer</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="282"/>
        <source>&amp;Redo</source>
        <translation>&amp;Rehacer</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="284"/>
        <location filename="../app/studio/MainWindow.cpp" line="295"/>
        <source>Ctrl+Shift+Z</source>
        <translation>Ctrl+Shift+Z</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="288"/>
        <source>&amp;View</source>
        <translation>&amp;Ver</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="289"/>
        <source>Zoom &amp;In</source>
        <translation>&amp;Acercar</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="291"/>
        <source>Zoom &amp;Out</source>
        <translation>A&amp;lejar</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="293"/>
        <source>Zoom to &amp;Extent</source>
        <translation>Ver &amp;todo</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="293"/>
        <source>Ctrl+Shift+F</source>
        <translation>Ctrl+Shift+F</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="295"/>
        <source>Zoom to &amp;Zone</source>
        <translation>Ver la &amp;zona</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="296"/>
        <source>Ctrl+Shift+J</source>
        <translation>Ctrl+Shift+J</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="298"/>
        <source>Zoom to &amp;Grid</source>
        <translation>Ver la &amp;cuadrícula</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="298"/>
        <source>Ctrl+Shift+G</source>
        <translation>Ctrl+Shift+G</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="302"/>
        <source>&amp;Pan</source>
        <translation>&amp;Desplazar</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="302"/>
        <source>P</source>
        <translation>P</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="308"/>
        <source>&amp;Panels</source>
        <translation>&amp;Paneles</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="312"/>
        <source>&amp;Zone</source>
        <translation>&amp;Zona</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="313"/>
        <source>&amp;Draw Zone</source>
        <translation>&amp;Dibujar zona</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="313"/>
        <source>Ctrl+D</source>
        <translation>Ctrl+D</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="314"/>
        <source>Click the vertices; double-click or Enter to finish, Esc to cancel, Backspace to remove the last vertex</source>
        <translation>Haga clic en los vértices; doble clic o Intro para terminar, Esc para cancelar, Retroceso para quitar el último vértice</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="317"/>
        <source>&amp;Edit Vertices</source>
        <translation>&amp;Editar vértices</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="317"/>
        <source>Ctrl+Shift+E</source>
        <translation>Ctrl+Shift+E</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="318"/>
        <source>Drag a vertex of the selected zone to move it; double-click an edge to insert one</source>
        <translation>Arrastre un vértice de la zona seleccionada para moverlo; doble clic en un lado para insertar uno</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="321"/>
        <source>&amp;Select Zone</source>
        <translation>&amp;Seleccionar zona</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="321"/>
        <source>S</source>
        <translation>S</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="322"/>
        <source>Click a zone to select it (the zone the grid is built for); Delete removes it; drag to pan</source>
        <translation>Haga clic en una zona para seleccionarla (la zona para la que se construye la cuadrícula); Supr la elimina; arrastre para desplazar</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="330"/>
        <source>&amp;Rename Zone…</source>
        <translation>&amp;Renombrar zona…</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="330"/>
        <source>F2</source>
        <translation>F2</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="336"/>
        <source>Rename Zone</source>
        <translation>Renombrar zona</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="336"/>
        <source>Name:</source>
        <translation>Nombre:</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="340"/>
        <source>De&amp;lete Zone</source>
        <translation>&amp;Borrar zona</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="340"/>
        <source>Ctrl+Del</source>
        <translation>Ctrl+Del</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="342"/>
        <source>Ctrl+Shift+I</source>
        <translation>Ctrl+Shift+I</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="345"/>
        <source>Import Zone</source>
        <translation>Importar zona</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="346"/>
        <source>Polygon layers (*.geojson *.json *.gpkg *.shp *.fgb *.kml);;All files (*)</source>
        <translation>Capas de polígonos (*.geojson *.json *.gpkg *.shp *.fgb *.kml);;Todos los archivos (*)</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="372"/>
        <source>&amp;Grid</source>
        <translation>&amp;Cuadrícula</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="373"/>
        <source>&amp;Build Grid</source>
        <translation>&amp;Construir cuadrícula</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="373"/>
        <source>Ctrl+B</source>
        <translation>Ctrl+B</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="375"/>
        <source>&amp;Cancel Build</source>
        <translation>Ca&amp;ncelar construcción</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="375"/>
        <source>Ctrl+.</source>
        <translation>Ctrl+.</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="378"/>
        <source>E&amp;xport Grid…</source>
        <translation>E&amp;xportar cuadrícula…</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="378"/>
        <source>Ctrl+Shift+X</source>
        <translation>Ctrl+Shift+X</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="380"/>
        <source>Export Grid</source>
        <translation>Exportar cuadrícula</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="381"/>
        <source>GeoPackage (*.gpkg);;Cell table (*.jsonl);;Statistics CSV (*.csv);;Statistics JSON (*.json)</source>
        <translation>GeoPackage (*.gpkg);;Tabla de celdas (*.jsonl);;Estadísticas CSV (*.csv);;Estadísticas JSON (*.json)</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="742"/>
        <source>The language changes the next time PatrolStudio starts</source>
        <translation>El idioma cambiará la próxima vez que se inicie PatrolStudio</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="394"/>
        <source>&amp;Help</source>
        <translation>A&amp;yuda</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="389"/>
        <source>&amp;Preferences…</source>
        <translation>&amp;Preferencias…</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="395"/>
        <source>&amp;About PatrolStudio</source>
        <translation>&amp;Acerca de PatrolStudio</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="397"/>
        <source>About PatrolStudio</source>
        <translation>Acerca de PatrolStudio</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="398"/>
        <source>&lt;b&gt;PatrolStudio %1&lt;/b&gt;&lt;p&gt;Plans police patrol routes with cooperative multi-agent reinforcement learning (after Palma-Borda et al., “Cooperative Patrol Routing”).&lt;/p&gt;</source>
        <translation>&lt;b&gt;PatrolStudio %1&lt;/b&gt;&lt;p&gt;Planifica rutas de patrulla policial con aprendizaje por refuerzo multiagente cooperativo (según Palma-Borda et al., «Cooperative Patrol Routing»).&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="404"/>
        <source>Main</source>
        <translation>Principal</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="455"/>
        <source>Recover Project</source>
        <translation>Recuperar proyecto</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="456"/>
        <source>PatrolStudio did not close normally while “%1” had unsaved changes.
Recover them from the autosave of %2?</source>
        <translation>PatrolStudio no se cerró con normalidad cuando «%1» tenía cambios sin guardar.
¿Recuperarlos del autoguardado de %2?</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="492"/>
        <location filename="../app/studio/MainWindow.cpp" line="989"/>
        <source>Zone %1</source>
        <translation>Zona %1</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="530"/>
        <source>New project: open streets and crimes (File menu), draw a zone, then build the grid</source>
        <translation>Proyecto nuevo: abra calles y delitos (menú Archivo), dibuje una zona y construya la cuadrícula</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="538"/>
        <source>Save the changes to the project first?</source>
        <translation>¿Guardar antes los cambios del proyecto?</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="566"/>
        <source>Saved %1</source>
        <translation>Guardado %1</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="579"/>
        <source>PatrolStudio map</source>
        <translation>Mapa de PatrolStudio</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="582"/>
        <source>map export %1: the file cannot be written</source>
        <translation>exportación del mapa %1: no se puede escribir el archivo</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="596"/>
        <source>map export %1: the file cannot be written (use .png or .svg)</source>
        <translation>exportación del mapa %1: no se puede escribir el archivo (use .png o .svg)</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="600"/>
        <location filename="../app/studio/MainWindow.cpp" line="842"/>
        <source>Exported %1</source>
        <translation>Exportado %1</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="607"/>
        <source>Build grid: the project has no zone; draw or import one first</source>
        <translation>Construir cuadrícula: el proyecto no tiene ninguna zona; dibuje o importe una primero</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="611"/>
        <source>Building the grid…</source>
        <translation>Construyendo la cuadrícula…</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/studio/MainWindow.cpp" line="659"/>
        <source>%n street(s), %1 crimes — draw a zone (Ctrl+D), then build the grid (Ctrl+B)</source>
        <translation>
            <numerusform>%n calle, %1 delitos — dibuje una zona (Ctrl+D) y construya la cuadrícula (Ctrl+B)</numerusform>
            <numerusform>%n calles, %1 delitos — dibuje una zona (Ctrl+D) y construya la cuadrícula (Ctrl+B)</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="676"/>
        <source>M %1 · zone nodes %2 · aux %3 · edges %4 · %5 km² · crimes kept %6, dropped %7</source>
        <translation>M %1 · nodos de zona %2 · aux %3 · aristas %4 · %5 km² · delitos conservados %6, descartados %7</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="693"/>
        <source>E %1  N %2 m</source>
        <translation>E %1  N %2 m</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="709"/>
        <source>1 : %1</source>
        <translation>1 : %1</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="983"/>
        <source>Draw zone: open the streets first (File &gt; Open Streets), so that the studio knows where and in which CRS to draw</source>
        <translation>Dibujar zona: abra primero las calles (Archivo &gt; Abrir calles), para que el estudio sepa dónde y en qué SRC dibujar</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/studio/MainWindow.cpp" line="1042"/>
        <source>Import %n zone(s)</source>
        <translation>
            <numerusform>Importar %n zona</numerusform>
            <numerusform>Importar %n zonas</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="1079"/>
        <source>Open %1: %2</source>
        <translation>Abrir %1: %2</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="1083"/>
        <source>Open %1: the file %2 has no layer</source>
        <translation>Abrir %1: el archivo %2 no tiene ninguna capa</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="1096"/>
        <source>Open %1: the file %2 has no layer of that geometry</source>
        <translation>Abrir %1: el archivo %2 no tiene ninguna capa de esa geometría</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="1105"/>
        <source>Open streets: the file %1 does not exist</source>
        <translation>Abrir calles: el archivo %1 no existe</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="1125"/>
        <source>Open crimes: the file %1 does not exist</source>
        <translation>Abrir delitos: el archivo %1 no existe</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="1165"/>
        <source>Dropped file: %1</source>
        <translation>Archivo soltado: %1</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="1180"/>
        <source>dropped file</source>
        <translation>archivo soltado</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="1200"/>
        <source>Dropped file %1: no line, point or polygon layer</source>
        <translation>Archivo soltado %1: no tiene capa de líneas, puntos ni polígonos</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="1223"/>
        <source>Reading the streets and crimes…</source>
        <translation>Leyendo las calles y los delitos…</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="538"/>
        <location filename="../app/studio/MainWindow.cpp" line="717"/>
        <source>PatrolStudio</source>
        <translation>PatrolStudio</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="342"/>
        <source>&amp;Import Zones…</source>
        <translation>&amp;Importar zonas…</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="343"/>
        <source>Add zones from a polygon layer (police beats, districts), named by an attribute</source>
        <translation>Añadir zonas desde una capa de polígonos (sectores policiales, distritos), con el nombre de un atributo</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="349"/>
        <source>zones</source>
        <translation>zonas</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="779"/>
        <source>Untitled</source>
        <translation>Sin título</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="781"/>
        <source>%1%2 — PatrolStudio</source>
        <translation>%1%2 — PatrolStudio</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="791"/>
        <source>The %1 file %2 is missing</source>
        <translation>Falta el archivo de %1 %2</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="794"/>
        <source>Locate the %1 file %2</source>
        <translation>Localice el archivo de %1 %2</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="801"/>
        <location filename="../app/studio/MainWindow.cpp" line="1110"/>
        <source>streets</source>
        <translation>calles</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="802"/>
        <location filename="../app/studio/MainWindow.cpp" line="1131"/>
        <source>crimes</source>
        <translation>delitos</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="805"/>
        <source>zone %1</source>
        <translation>zona %1</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="825"/>
        <source>Export grid: there is no grid yet; build one first</source>
        <translation>Exportar cuadrícula: aún no hay cuadrícula; construya una primero</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="830"/>
        <source>Export grid %1: the file name must end in .gpkg, .jsonl, .csv or .json</source>
        <translation>Exportar cuadrícula %1: el nombre del archivo debe terminar en .gpkg, .jsonl, .csv o .json</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="908"/>
        <source>Autosave failed: %1</source>
        <translation>Falló el autoguardado: %1</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="938"/>
        <source>&amp;%1 %2</source>
        <translation>&amp;%1 %2</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="1019"/>
        <location filename="../app/studio/MainWindow.cpp" line="1038"/>
        <source>Import zone: the file %1 does not exist</source>
        <translation>Importar zona: el archivo %1 no existe</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="1063"/>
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
    <name>patrol::studio::PreferencesDialog</name>
    <message>
        <location filename="../app/studio/PreferencesDialog.cpp" line="17"/>
        <source>Preferences</source>
        <translation>Preferencias</translation>
    </message>
    <message>
        <location filename="../app/studio/PreferencesDialog.cpp" line="21"/>
        <source>System default</source>
        <translation>Predeterminado del sistema</translation>
    </message>
    <message>
        <location filename="../app/studio/PreferencesDialog.cpp" line="25"/>
        <source>&amp;Language:</source>
        <translation>&amp;Idioma:</translation>
    </message>
    <message>
        <location filename="../app/studio/PreferencesDialog.cpp" line="28"/>
        <source> min</source>
        <translation> min</translation>
    </message>
    <message>
        <location filename="../app/studio/PreferencesDialog.cpp" line="30"/>
        <source>Unsaved changes are written to a side file this often, for recovery after a crash</source>
        <translation>Los cambios sin guardar se escriben en un archivo aparte con esta frecuencia, para recuperarlos tras un cierre inesperado</translation>
    </message>
    <message>
        <location filename="../app/studio/PreferencesDialog.cpp" line="31"/>
        <source>&amp;Autosave every:</source>
        <translation>&amp;Autoguardado cada:</translation>
    </message>
    <message>
        <location filename="../app/studio/PreferencesDialog.cpp" line="33"/>
        <source>A new language applies the next time PatrolStudio starts.</source>
        <translation>Un idioma nuevo se aplica la próxima vez que se inicie PatrolStudio.</translation>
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
    <name>patrol::studio::StudyDock</name>
    <message>
        <location filename="../app/studio/StudyDock.cpp" line="29"/>
        <source>Patrol Count</source>
        <translation>Número de patrullas</translation>
    </message>
    <message>
        <location filename="../app/studio/StudyDock.cpp" line="42"/>
        <source>from N = </source>
        <translation>desde N = </translation>
    </message>
    <message>
        <location filename="../app/studio/StudyDock.cpp" line="43"/>
        <source>to </source>
        <translation>hasta </translation>
    </message>
    <message>
        <location filename="../app/studio/StudyDock.cpp" line="46"/>
        <source>Patrols:</source>
        <translation>Patrullas:</translation>
    </message>
    <message>
        <location filename="../app/studio/StudyDock.cpp" line="48"/>
        <source>best (highest σ)</source>
        <translation>mejor (mayor σ)</translation>
    </message>
    <message>
        <location filename="../app/studio/StudyDock.cpp" line="49"/>
        <source>random</source>
        <translation>aleatorio</translation>
    </message>
    <message>
        <location filename="../app/studio/StudyDock.cpp" line="50"/>
        <source>S&amp;tart:</source>
        <translation>I&amp;nicio:</translation>
    </message>
    <message>
        <location filename="../app/studio/StudyDock.cpp" line="54"/>
        <source>Episodes per N from a random start (the greedy from the best start is deterministic: 1)</source>
        <translation>Episodios por N desde un inicio aleatorio (el voraz desde el mejor inicio es determinista: 1)</translation>
    </message>
    <message>
        <location filename="../app/studio/StudyDock.cpp" line="55"/>
        <source>&amp;Episodes:</source>
        <translation>&amp;Episodios:</translation>
    </message>
    <message>
        <location filename="../app/studio/StudyDock.cpp" line="58"/>
        <source>&amp;Run Study</source>
        <translation>&amp;Ejecutar estudio</translation>
    </message>
    <message>
        <location filename="../app/studio/StudyDock.cpp" line="59"/>
        <source>&amp;Cancel</source>
        <translation>&amp;Cancelar</translation>
    </message>
    <message>
        <location filename="../app/studio/StudyDock.cpp" line="70"/>
        <source>patrols N</source>
        <translation>patrullas N</translation>
    </message>
    <message>
        <location filename="../app/studio/StudyDock.cpp" line="71"/>
        <source>coverage W (greedy)</source>
        <translation>cobertura W (voraz)</translation>
    </message>
    <message>
        <location filename="../app/studio/StudyDock.cpp" line="84"/>
        <source>knee of %1</source>
        <translation>codo de %1</translation>
    </message>
    <message>
        <location filename="../app/studio/StudyDock.cpp" line="106"/>
        <source>Study cancelled.</source>
        <translation>Estudio cancelado.</translation>
    </message>
    <message>
        <location filename="../app/studio/StudyDock.cpp" line="213"/>
        <source>%1 at N = %2</source>
        <translation>%1 en N = %2</translation>
    </message>
    <message>
        <location filename="../app/studio/StudyDock.cpp" line="215"/>
        <source>%1: none (more patrols keep paying off)</source>
        <translation>%1: ninguno (más patrullas siguen compensando)</translation>
    </message>
    <message>
        <location filename="../app/studio/StudyDock.cpp" line="222"/>
        <source>Knee (circled): %1.</source>
        <translation>Codo (en un círculo): %1.</translation>
    </message>
</context>
<context>
    <name>patrol::studio::TrainingDock</name>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="36"/>
        <source>env steps</source>
        <translation>pasos de entorno</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="58"/>
        <source>Training</source>
        <translation>Entrenamiento</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="70"/>
        <source>&amp;Algorithm:</source>
        <translation>&amp;Algoritmo:</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="72"/>
        <source>lean (for this CPU)</source>
        <translation>ligero (para esta CPU)</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="73"/>
        <source>paper (§7, slow on a CPU)</source>
        <translation>artículo (§7, lento en una CPU)</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="74"/>
        <source>&amp;Preset:</source>
        <translation>&amp;Preajuste:</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="79"/>
        <source>N = </source>
        <translation>N = </translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="83"/>
        <source>L = </source>
        <translation>L = </translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="86"/>
        <source>Patrols, line of sight:</source>
        <translation>Patrullas, línea de visión:</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="88"/>
        <source>best (highest σ)</source>
        <translation>mejor (mayor σ)</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="89"/>
        <source>random</source>
        <translation>aleatorio</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="90"/>
        <source>S&amp;tart:</source>
        <translation>I&amp;nicio:</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="96"/>
        <source>ν = </source>
        <translation>ν = </translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="100"/>
        <source>η = </source>
        <translation>η = </translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="104"/>
        <source>α = </source>
        <translation>α = </translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="107"/>
        <source>Reward:</source>
        <translation>Recompensa:</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="112"/>
        <source>seed </source>
        <translation>semilla </translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="116"/>
        <source> k steps</source>
        <translation> k pasos</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="117"/>
        <source>Training budget in thousands of env steps (one env step moves all N patrols once)</source>
        <translation>Presupuesto de entrenamiento en miles de pasos de entorno (un paso de entorno mueve una vez las N patrullas)</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="121"/>
        <source> thr.</source>
        <translation> hilos</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="124"/>
        <source>Seed, budget, threads:</source>
        <translation>Semilla, presupuesto, hilos:</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="128"/>
        <source>&amp;Start</source>
        <translation>&amp;Iniciar</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="129"/>
        <location filename="../app/studio/TrainingDock.cpp" line="294"/>
        <source>&amp;Pause</source>
        <translation>&amp;Pausar</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="130"/>
        <source>&amp;Cancel</source>
        <translation>&amp;Cancelar</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="131"/>
        <source>Save &amp;Plot…</source>
        <translation>Guardar &amp;gráfico…</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="143"/>
        <source>episode reward</source>
        <translation>recompensa del episodio</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="144"/>
        <source>loss, entropy, KL</source>
        <translation>pérdida, entropía, KL</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="145"/>
        <source>coverage W</source>
        <translation>cobertura W</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="146"/>
        <source>Reward</source>
        <translation>Recompensa</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="147"/>
        <source>Losses</source>
        <translation>Pérdidas</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="148"/>
        <source>Coverage</source>
        <translation>Cobertura</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="153"/>
        <source>max</source>
        <translation>máx.</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="154"/>
        <source>min</source>
        <translation>mín.</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="157"/>
        <source>mean</source>
        <translation>media</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="158"/>
        <source>policy loss</source>
        <translation>pérdida de la política</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="159"/>
        <location filename="../app/studio/TrainingDock.cpp" line="164"/>
        <source>value loss</source>
        <translation>pérdida del valor</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="160"/>
        <source>entropy</source>
        <translation>entropía</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="161"/>
        <source>KL</source>
        <translation>KL</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="170"/>
        <source>%1 greedy</source>
        <translation>%1 voraz</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="186"/>
        <source>Cancelled after %1 env steps; the checkpoint of the last complete iteration is in %2</source>
        <translation>Cancelado tras %1 pasos de entorno; el punto de control de la última iteración completa está en %2</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="188"/>
        <source>Finished: %1 env steps, W3 %2 (greedy %3)</source>
        <translation>Terminado: %1 pasos de entorno, W3 %2 (voraz %3)</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="211"/>
        <source>Save Plot</source>
        <translation>Guardar gráfico</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="211"/>
        <source>PNG image (*.png);;SVG image (*.svg);;PDF (*.pdf)</source>
        <translation>Imagen PNG (*.png);;Imagen SVG (*.svg);;PDF (*.pdf)</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="258"/>
        <source>Train: build a grid first</source>
        <translation>Entrenar: construya primero una cuadrícula</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="294"/>
        <source>&amp;Resume</source>
        <translation>&amp;Reanudar</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="307"/>
        <source>%1 of %2 env steps · %3 env-steps/s · ETA %4:%5</source>
        <translation>%1 de %2 pasos de entorno · %3 pasos/s · tiempo restante %4:%5</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="381"/>
        <source>Save plot: cannot write %1 (expected a .png, .svg or .pdf file in a writable folder)</source>
        <translation>Guardar gráfico: no se puede escribir %1 (se esperaba un archivo .png, .svg o .pdf en una carpeta con permiso de escritura)</translation>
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
