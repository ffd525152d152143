<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="es_ES">
<context>
    <name>main</name>
    <message>
        <location filename="../app/studio/StudioMain.cpp" line="39"/>
        <source>PatrolStudio: plan police patrol routes with cooperative multi-agent RL.</source>
        <translation>PatrolStudio: planifica rutas de patrulla policial con aprendizaje por refuerzo multiagente cooperativo.</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioMain.cpp" line="43"/>
        <source>Project file (.patrolproj) to open; default: the bundled Mesa sample.</source>
        <translation>Archivo de proyecto (.patrolproj) que abrir; por defecto, la muestra de Mesa incluida.</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioMain.cpp" line="45"/>
        <source>Save the window to FILE once the grid is shown, then quit.</source>
        <translation>Guarda la ventana en FILE cuando se muestre la cuadrícula y sale.</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioMain.cpp" line="49"/>
        <source>User interface language (en, es); default: the system&apos;s, or the one saved in the settings.</source>
        <translation>Idioma de la interfaz (en, es); por defecto, el del sistema o el guardado en la configuración.</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioMain.cpp" line="52"/>
        <source>Start with a new, empty project instead of the sample.</source>
        <translation>Empezar con un proyecto nuevo y vacío en lugar del ejemplo.</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioMain.cpp" line="55"/>
        <source>Start in teaching mode: the guided class walkthrough (data, zone, grid, greedy, training, replay, comparison, upper bound).</source>
        <translation>Empezar en modo de enseñanza: el recorrido guiado para la clase (datos, zona, cuadrícula, voraz, entrenamiento, reproducción, comparación, cota superior).</translation>
    </message>
</context>
<context>
    <name>patrol::AuditTableRows</name>
    <message>
        <location filename="../app/report/AuditTableRows.cpp" line="18"/>
        <source>Shifts recorded</source>
        <translation>Turnos registrados</translation>
    </message>
    <message>
        <location filename="../app/report/AuditTableRows.cpp" line="18"/>
        <source>The number of recorded shifts (episodes) the numbers below are computed from.</source>
        <translation>El número de turnos registrados (episodios) con los que se calculan las cifras de abajo.</translation>
    </message>
    <message>
        <location filename="../app/report/AuditTableRows.cpp" line="20"/>
        <source>Concentration (Gini)</source>
        <translation>Concentración (Gini)</translation>
    </message>
    <message>
        <location filename="../app/report/AuditTableRows.cpp" line="21"/>
        <source>How unevenly patrol time is spread over the zone&apos;s cells: 0 is perfectly even, 1 is a single cell.</source>
        <translation>Cuán desigual se reparte el tiempo de patrulla entre las celdas de la zona: 0 es un reparto perfectamente igual, 1 es una sola celda.</translation>
    </message>
    <message>
        <location filename="../app/report/AuditTableRows.cpp" line="23"/>
        <source>Concentration for the visits made</source>
        <translation>Concentración para las visitas hechas</translation>
    </message>
    <message>
        <location filename="../app/report/AuditTableRows.cpp" line="24"/>
        <source>The Gini measured against the most even spread the recorded visits could have had (Bernasco and Steenbeek 2017).</source>
        <translation>El Gini medido frente al reparto más igual que podrían haber tenido las visitas registradas (Bernasco y Steenbeek 2017).</translation>
    </message>
    <message>
        <location filename="../app/report/AuditTableRows.cpp" line="26"/>
        <source>Patrol time to move</source>
        <translation>Tiempo de patrulla por mover</translation>
    </message>
    <message>
        <location filename="../app/report/AuditTableRows.cpp" line="27"/>
        <source>The share of patrol time that would have to move to other cells to match where the crime is (dissimilarity).</source>
        <translation>La parte del tiempo de patrulla que tendría que moverse a otras celdas para coincidir con dónde está el delito (disimilitud).</translation>
    </message>
    <message>
        <location filename="../app/report/AuditTableRows.cpp" line="29"/>
        <source>Most over-patrolled cell</source>
        <translation>Celda más sobrepatrullada</translation>
    </message>
    <message>
        <location filename="../app/report/AuditTableRows.cpp" line="30"/>
        <source>The largest ratio of a cell&apos;s share of patrol time to its share of the crime (dosage).</source>
        <translation>La mayor razón entre la parte del tiempo de patrulla de una celda y su parte del delito (dosis).</translation>
    </message>
    <message>
        <location filename="../app/report/AuditTableRows.cpp" line="32"/>
        <source>Typical cell&apos;s dosage</source>
        <translation>Dosis de la celda típica</translation>
    </message>
    <message>
        <location filename="../app/report/AuditTableRows.cpp" line="33"/>
        <source>The median ratio of patrol share to crime share over the cells with crime: 1 means patrolled as much as its crime.</source>
        <translation>La mediana de la razón entre la parte de patrulla y la parte del delito en las celdas con delito: 1 significa patrullada tanto como su delito.</translation>
    </message>
    <message>
        <location filename="../app/report/AuditTableRows.cpp" line="35"/>
        <source>Time on the hottest 3 %</source>
        <translation>Tiempo en el 3 % más caliente</translation>
    </message>
    <message>
        <location filename="../app/report/AuditTableRows.cpp" line="36"/>
        <source>The share of patrol time spent on the Top 3 % cells by crime weight.</source>
        <translation>La parte del tiempo de patrulla pasada en el 3 % de celdas con más peso de delito.</translation>
    </message>
    <message>
        <location filename="../app/report/AuditTableRows.cpp" line="38"/>
        <source>Crime on the hottest 3 %</source>
        <translation>Delito en el 3 % más caliente</translation>
    </message>
    <message>
        <location filename="../app/report/AuditTableRows.cpp" line="39"/>
        <source>The share of the crime weight that lies on the Top 3 % cells, to compare with the time spent there.</source>
        <translation>La parte del peso del delito que está en el 3 % de celdas más calientes, para compararla con el tiempo pasado allí.</translation>
    </message>
    <message>
        <location filename="../app/report/AuditTableRows.cpp" line="41"/>
        <source>Crime never watched</source>
        <translation>Delito nunca vigilado</translation>
    </message>
    <message>
        <location filename="../app/report/AuditTableRows.cpp" line="42"/>
        <source>The share of the crime weight on cells that no recorded shift ever visits.</source>
        <translation>La parte del peso del delito en celdas que ningún turno registrado visita nunca.</translation>
    </message>
    <message>
        <location filename="../app/report/AuditTableRows.cpp" line="44"/>
        <source>Crime unwatched in one shift</source>
        <translation>Delito sin vigilar en un turno</translation>
    </message>
    <message>
        <location filename="../app/report/AuditTableRows.cpp" line="45"/>
        <source>The share of the crime weight on cells a single shift misses, on average over the shifts.</source>
        <translation>La parte del peso del delito en las celdas que un solo turno no visita, en promedio sobre los turnos.</translation>
    </message>
    <message>
        <location filename="../app/report/AuditTableRows.cpp" line="47"/>
        <source>Best target for an observer</source>
        <translation>Mejor objetivo para un observador</translation>
    </message>
    <message>
        <location filename="../app/report/AuditTableRows.cpp" line="48"/>
        <source>The largest crime share left unwatched on one cell, q·(1 − coverage), for someone who knows the schedule.</source>
        <translation>La mayor parte del delito que queda sin vigilar en una celda, q·(1 − cobertura), para quien conoce el horario.</translation>
    </message>
    <message>
        <location filename="../app/report/AuditTableRows.cpp" line="50"/>
        <source>That cell</source>
        <translation>Esa celda</translation>
    </message>
    <message>
        <location filename="../app/report/AuditTableRows.cpp" line="50"/>
        <source>The node id of the cell most exposed to such an observer.</source>
        <translation>El identificador de nodo de la celda más expuesta a ese observador.</translation>
    </message>
    <message>
        <location filename="../app/report/AuditTableRows.cpp" line="52"/>
        <source>Where a patrol is, guessed</source>
        <translation>Dónde está una patrulla, adivinado</translation>
    </message>
    <message>
        <location filename="../app/report/AuditTableRows.cpp" line="53"/>
        <source>How often an observer who guesses each patrol&apos;s most likely cell at each step is right: 1 for a fixed plan.</source>
        <translation>Con qué frecuencia acierta un observador que apuesta por la celda más probable de cada patrulla en cada paso: 1 para un plan fijo.</translation>
    </message>
    <message>
        <location filename="../app/report/AuditTableRows.cpp" line="55"/>
        <source>Same streets every shift</source>
        <translation>Mismas calles en cada turno</translation>
    </message>
    <message>
        <location filename="../app/report/AuditTableRows.cpp" line="56"/>
        <source>The mean overlap of the streets visited by two shifts: 1 when every shift visits the same cells.</source>
        <translation>El solapamiento medio de las calles visitadas por dos turnos: 1 cuando todos los turnos visitan las mismas celdas.</translation>
    </message>
    <message>
        <location filename="../app/report/AuditTableRows.cpp" line="58"/>
        <source>Next move, unpredictability</source>
        <translation>Próximo movimiento, imprevisibilidad</translation>
    </message>
    <message>
        <location filename="../app/report/AuditTableRows.cpp" line="59"/>
        <source>The entropy rate of the patrols&apos; moves in nats per step: 0 when every next move can be foretold.</source>
        <translation>La tasa de entropía de los movimientos de las patrullas en nats por paso: 0 cuando cada próximo movimiento se puede prever.</translation>
    </message>
    <message>
        <location filename="../app/report/AuditTableRows.cpp" line="61"/>
        <source>Return time, unpredictability</source>
        <translation>Tiempo de regreso, imprevisibilidad</translation>
    </message>
    <message>
        <location filename="../app/report/AuditTableRows.cpp" line="62"/>
        <source>The entropy of the time until a patrol comes back to a hot cell, in nats, averaged over the Top 3 % cells.</source>
        <translation>La entropía del tiempo hasta que una patrulla vuelve a una celda caliente, en nats, promediada sobre el 3 % de celdas más calientes.</translation>
    </message>
    <message>
        <location filename="../app/report/AuditTableRows.cpp" line="64"/>
        <source>Route entropy</source>
        <translation>Entropía de las rutas</translation>
    </message>
    <message>
        <location filename="../app/report/AuditTableRows.cpp" line="64"/>
        <source>The route entropy of the paper&apos;s evaluation: 0 for a fixed plan.</source>
        <translation>La entropía de las rutas de la evaluación del artículo: 0 para un plan fijo.</translation>
    </message>
    <message>
        <location filename="../app/report/AuditTableRows.cpp" line="66"/>
        <source>Route entropy, of its maximum</source>
        <translation>Entropía de las rutas, sobre su máximo</translation>
    </message>
    <message>
        <location filename="../app/report/AuditTableRows.cpp" line="67"/>
        <source>The route entropy divided by its largest possible value for this zone, ln |C|.</source>
        <translation>La entropía de las rutas dividida por su mayor valor posible para esta zona, ln |C|.</translation>
    </message>
    <message>
        <location filename="../app/report/AuditTableRows.cpp" line="75"/>
        <source>%1: patrol share</source>
        <translation>%1: parte de patrulla</translation>
    </message>
    <message>
        <location filename="../app/report/AuditTableRows.cpp" line="75"/>
        <source>The share of patrol time spent in this area.</source>
        <translation>La parte del tiempo de patrulla pasada en esta área.</translation>
    </message>
    <message>
        <location filename="../app/report/AuditTableRows.cpp" line="77"/>
        <source>%1: crime share</source>
        <translation>%1: parte del delito</translation>
    </message>
    <message>
        <location filename="../app/report/AuditTableRows.cpp" line="77"/>
        <source>The share of the crime weight that lies in this area.</source>
        <translation>La parte del peso del delito que está en esta área.</translation>
    </message>
    <message>
        <location filename="../app/report/AuditTableRows.cpp" line="79"/>
        <source>%1: weight share</source>
        <translation>%1: parte del peso</translation>
    </message>
    <message>
        <location filename="../app/report/AuditTableRows.cpp" line="79"/>
        <source>This area&apos;s share of the chosen attribute (e.g. of the population).</source>
        <translation>La parte de esta área en el atributo elegido (p. ej. en la población).</translation>
    </message>
    <message>
        <location filename="../app/report/AuditTableRows.cpp" line="81"/>
        <source>%1: exposure ratio</source>
        <translation>%1: razón de exposición</translation>
    </message>
    <message>
        <location filename="../app/report/AuditTableRows.cpp" line="82"/>
        <source>Patrol share over weight share: above 1, the area&apos;s people see more police than their number would give them.</source>
        <translation>Parte de patrulla entre parte del peso: por encima de 1, la gente del área ve más policía de la que le correspondería por su número.</translation>
    </message>
    <message>
        <location filename="../app/report/AuditTableRows.cpp" line="94"/>
        <source>Most patrolled area for its people</source>
        <translation>Área más patrullada para su gente</translation>
    </message>
    <message>
        <location filename="../app/report/AuditTableRows.cpp" line="94"/>
        <source>The area with the highest exposure ratio.</source>
        <translation>El área con la mayor razón de exposición.</translation>
    </message>
    <message>
        <location filename="../app/report/AuditTableRows.cpp" line="95"/>
        <source>Least patrolled area for its people</source>
        <translation>Área menos patrullada para su gente</translation>
    </message>
    <message>
        <location filename="../app/report/AuditTableRows.cpp" line="95"/>
        <source>The area with the lowest exposure ratio.</source>
        <translation>El área con la menor razón de exposición.</translation>
    </message>
    <message>
        <location filename="../app/report/AuditTableRows.cpp" line="98"/>
        <source>Crime map drift</source>
        <translation>Deriva del mapa del delito</translation>
    </message>
    <message>
        <location filename="../app/report/AuditTableRows.cpp" line="99"/>
        <source>How far a crime map re-estimated only from what patrols see drifts from the true one after the last round (0 = none, 1 = entirely elsewhere).</source>
        <translation>Cuánto se aleja del verdadero un mapa del delito reestimado solo con lo que ven las patrullas tras la última ronda (0 = nada, 1 = en otro sitio por completo).</translation>
    </message>
    <message>
        <location filename="../app/report/AuditTableRows.cpp" line="101"/>
        <source>Drift, corrected</source>
        <translation>Deriva, corregida</translation>
    </message>
    <message>
        <location filename="../app/report/AuditTableRows.cpp" line="102"/>
        <source>The same drift when incidents found on heavily patrolled cells are thinned out (Ensign et al. 2018).</source>
        <translation>La misma deriva cuando se descartan en parte los incidentes hallados en celdas muy patrulladas (Ensign et al. 2018).</translation>
    </message>
</context>
<context>
    <name>patrol::MapRenderer</name>
    <message>
        <location filename="../widgets/MapRenderer.cpp" line="214"/>
        <source>Observer exposure, %1: crime share × (1 − coverage)</source>
        <translation>Exposición al observador, %1: parte del delito × (1 − cobertura)</translation>
    </message>
    <message>
        <location filename="../widgets/MapRenderer.cpp" line="226"/>
        <source>Dosage, %1: patrol share / crime share (log scale)</source>
        <translation>Dosis, %1: parte de patrulla / parte del delito (escala log.)</translation>
    </message>
    <message>
        <location filename="../widgets/MapRenderer.cpp" line="719"/>
        <source>%1 km</source>
        <translation>%1 km</translation>
    </message>
    <message>
        <location filename="../widgets/MapRenderer.cpp" line="719"/>
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
    <message>
        <location filename="../widgets/MapRenderer.cpp" line="755"/>
        <source>N</source>
        <translation>N</translation>
    </message>
    <message>
        <location filename="../widgets/MapRenderer.cpp" line="796"/>
        <source>σ: expected crime weight per shift (log scale)</source>
        <translation>σ: peso esperado de delitos por turno (escala logarítmica)</translation>
    </message>
    <message>
        <location filename="../widgets/MapRenderer.cpp" line="796"/>
        <source>σ: expected crime weight per shift</source>
        <translation>σ: peso esperado de delitos por turno</translation>
    </message>
    <message>
        <location filename="../widgets/MapRenderer.cpp" line="806"/>
        <source>Padding cell, outside the zone (%1)</source>
        <translation>Celda de relleno, fuera de la zona (%1)</translation>
    </message>
    <message>
        <location filename="../widgets/MapRenderer.cpp" line="812"/>
        <source>Other (%1)</source>
        <translation>Otros (%1)</translation>
    </message>
    <message>
        <location filename="../widgets/MapRenderer.cpp" line="812"/>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <location filename="../widgets/MapRenderer.cpp" line="814"/>
        <source>Crime, kept (%1)</source>
        <translation>Delito, conservado (%1)</translation>
    </message>
    <message>
        <location filename="../widgets/MapRenderer.cpp" line="817"/>
        <source>Crime (%1)</source>
        <translation>Delito (%1)</translation>
    </message>
    <message>
        <location filename="../widgets/MapRenderer.cpp" line="820"/>
        <source>Crime, dropped (%1)</source>
        <translation>Delito, descartado (%1)</translation>
    </message>
    <message>
        <location filename="../widgets/MapRenderer.cpp" line="823"/>
        <source>Crime, filtered out (%1)</source>
        <translation>Delito, excluido por el filtro (%1)</translation>
    </message>
    <message>
        <location filename="../widgets/MapRenderer.cpp" line="826"/>
        <source>No crime weight (no dosage)</source>
        <translation>Sin peso de delito (sin dosis)</translation>
    </message>
    <message>
        <location filename="../widgets/MapRenderer.cpp" line="828"/>
        <source>Zone</source>
        <translation>Zona</translation>
    </message>
    <message>
        <location filename="../widgets/MapRenderer.cpp" line="836"/>
        <source>Top %1 cells</source>
        <translation>Las %1 celdas con mayor σ</translation>
    </message>
    <message>
        <location filename="../widgets/MapRenderer.cpp" line="794"/>
        <source>Data (no grid yet)</source>
        <translation>Datos (aún sin cuadrícula)</translation>
    </message>
</context>
<context>
    <name>patrol::MapView</name>
    <message>
        <location filename="../widgets/MapView.cpp" line="320"/>
        <source>Click to show the legend; drag it to another corner</source>
        <translation>Haga clic para mostrar la leyenda; arrástrela a otra esquina</translation>
    </message>
    <message>
        <location filename="../widgets/MapView.cpp" line="321"/>
        <source>Click to fold the legend away; drag it to another corner</source>
        <translation>Haga clic para plegar la leyenda; arrástrela a otra esquina</translation>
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
        <location filename="../widgets/ZoneDrawTool.cpp" line="25"/>
        <source>Draw a zone: click on the map to place its first corner (Esc cancels)</source>
        <translation>Dibuje una zona: haga clic en el mapa para colocar su primera esquina (Esc cancela)</translation>
    </message>
    <message>
        <location filename="../widgets/ZoneDrawTool.cpp" line="27"/>
        <source>Click to place corner %1 (a zone needs 3 or more) · Backspace removes the last · Esc cancels</source>
        <translation>Haga clic para colocar la esquina %1 (una zona necesita 3 o más) · Retroceso quita la última · Esc cancela</translation>
    </message>
    <message>
        <location filename="../widgets/ZoneDrawTool.cpp" line="28"/>
        <source>Click to add corner %1 · double-click or Enter finishes the zone · Backspace removes the last · Esc cancels</source>
        <translation>Haga clic para añadir la esquina %1 · doble clic o Intro termina la zona · Retroceso quita la última · Esc cancela</translation>
    </message>
    <message>
        <location filename="../widgets/ZoneDrawTool.cpp" line="58"/>
        <source>Vertex %1 refused: its edge would cross edge %2–%3 and make the zone self-intersecting</source>
        <translation>Vértice %1 rechazado: su lado cortaría el lado %2–%3 y la zona se autointersecaría</translation>
    </message>
    <message>
        <location filename="../widgets/ZoneDrawTool.cpp" line="132"/>
        <source>A zone needs at least 3 vertices (%1 so far)</source>
        <translation>Una zona necesita al menos 3 vértices (%1 hasta ahora)</translation>
    </message>
    <message>
        <location filename="../widgets/ZoneDrawTool.cpp" line="136"/>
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
    <name>patrol::studio::AuditDock</name>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="95"/>
        <source>Audit</source>
        <translation>Auditoría</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="104"/>
        <source>best (highest σ)</source>
        <translation>mejor (σ más alta)</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="105"/>
        <source>random</source>
        <translation>aleatorio</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="106"/>
        <source>Where the patrols start: the N highest-σ cells, or random cells</source>
        <translation>Dónde empiezan las patrullas: las N celdas de σ más alta, o celdas aleatorias</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="107"/>
        <source>&amp;Start:</source>
        <translation>&amp;Inicio:</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="112"/>
        <source>Number of patrols N of the greedy (a trained run keeps its own)</source>
        <translation>Número de patrullas N de la voraz (un entrenamiento conserva el suyo)</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="113"/>
        <source>&amp;Patrols (N):</source>
        <translation>&amp;Patrullas (N):</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="118"/>
        <source>Shifts recorded per policy (the greedy from the best start is fixed and plays once)</source>
        <translation>Turnos registrados por política (la voraz desde el mejor inicio es fija y se juega una vez)</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="119"/>
        <source>S&amp;hifts:</source>
        <translation>&amp;Turnos:</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="124"/>
        <source>off</source>
        <translation>no</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="125"/>
        <source>Rounds of the feedback loop: each re-estimates the crime map from what the patrols saw and re-plans</source>
        <translation>Rondas del bucle de retroalimentación: cada una reestima el mapa del delito con lo que vieron las patrullas y replanifica</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="126"/>
        <source>&amp;Feedback rounds:</source>
        <translation>&amp;Rondas de retroalimentación:</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="129"/>
        <source>greedy</source>
        <translation>voraz</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="130"/>
        <source>planner</source>
        <translation>planificador</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="131"/>
        <source>Who re-plans each round on the estimated map: the greedy, or the planner (the most estimated crime in the top 20 % cells)</source>
        <translation>Quién replanifica cada ronda sobre el mapa estimado: la voraz, o el planificador (el mayor delito estimado en el 20 % de celdas más altas)</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="133"/>
        <source>Re-&amp;planned by:</source>
        <translation>Re&amp;planificado por:</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="138"/>
        <source>Recorded shifts of other policies (patrol evaluate --runs files), one column each</source>
        <translation>Turnos registrados de otras políticas (archivos de patrol evaluate --runs), una columna cada uno</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="139"/>
        <source>Runs files:</source>
        <translation>Archivos de turnos:</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="141"/>
        <source>Add…</source>
        <translation>Añadir…</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="142"/>
        <source>Remove</source>
        <translation>Quitar</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="148"/>
        <location filename="../app/studio/AuditDock.cpp" line="309"/>
        <source>none</source>
        <translation>ninguna</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="151"/>
        <source>Choose…</source>
        <translation>Elegir…</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="152"/>
        <source>A polygon layer of neighbourhoods or beats with a numeric attribute such as the population</source>
        <translation>Una capa de polígonos de barrios o sectores con un atributo numérico como la población</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="153"/>
        <source>Clear</source>
        <translation>Borrar</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="157"/>
        <source>Areas:</source>
        <translation>Áreas:</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="442"/>
        <source>Randomised planner</source>
        <translation>Planificador aleatorizado</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="160"/>
        <source>Also audit the shifts drawn from a mix of near-optimal plans, and plot what each coverage target costs in predictability (Trade-off tab)</source>
        <translation>Auditar también los turnos sorteados de una mezcla de planes casi óptimos, y trazar lo que cada objetivo de cobertura cuesta en previsibilidad (pestaña Compromiso)</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="162"/>
        <source>Tar&amp;get:</source>
        <translation>Ob&amp;jetivo:</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="170"/>
        <source>A&amp;udit</source>
        <translation>A&amp;uditar</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="172"/>
        <source>Audit the greedy, the project&apos;s trained runs and the runs files side by side</source>
        <translation>Audita la voraz, los entrenamientos del proyecto y los archivos de turnos uno al lado del otro</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="173"/>
        <source>Cancel</source>
        <translation>Cancelar</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="189"/>
        <source>The policy the map&apos;s Dosage and Observer exposure layers show (Layers dock)</source>
        <translation>La política que muestran las capas Dosis y Exposición al observador del mapa (panel Capas)</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="190"/>
        <source>On the &amp;map:</source>
        <translation>En el &amp;mapa:</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="207"/>
        <source>share of the cells, least patrolled first</source>
        <translation>parte de las celdas, las menos patrulladas primero</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="207"/>
        <source>share of patrol time</source>
        <translation>parte del tiempo de patrulla</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="211"/>
        <source>round</source>
        <translation>ronda</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="211"/>
        <source>drift from the true crime map</source>
        <translation>deriva respecto al mapa real del delito</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="213"/>
        <source>Numbers</source>
        <translation>Cifras</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="214"/>
        <source>Lorenz curves</source>
        <translation>Curvas de Lorenz</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="215"/>
        <source>Feedback loop</source>
        <translation>Bucle de retroalimentación</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="223"/>
        <source>Top %1 %</source>
        <translation>Top %1 %</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="225"/>
        <source>The hot spots whose coverage W is plotted: the ψ % highest-σ cells</source>
        <translation>Los puntos calientes cuya cobertura W se traza: el ψ % de celdas con mayor σ</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="226"/>
        <source>Co&amp;verage of:</source>
        <translation>Co&amp;bertura de:</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="231"/>
        <source>Positional predictability (1 = fully predictable)</source>
        <translation>Previsibilidad posicional (1 = del todo previsible)</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="239"/>
        <source>Trade-off</source>
        <translation>Compromiso</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="240"/>
        <source>Coverage against predictability: each policy, the deterministic plan and the randomised planner at coverage targets 80 % to 100 %</source>
        <translation>Cobertura frente a previsibilidad: cada política, el plan determinista y el planificador aleatorizado con objetivos de cobertura del 80 % al 100 %</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="243"/>
        <source>The share of patrol time the least patrolled cells get: the further below the diagonal, the more concentrated</source>
        <translation>La parte del tiempo de patrulla que reciben las celdas menos patrulladas: cuanto más por debajo de la diagonal, más concentrado</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="244"/>
        <source>The drift of a crime map re-estimated only from what the patrols saw, per round; dashed: with the correction</source>
        <translation>La deriva de un mapa del delito reestimado solo con lo que vieron las patrullas, por ronda; discontinua: con la corrección</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="267"/>
        <source>Audit canceled</source>
        <translation>Auditoría cancelada</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="273"/>
        <source>Audit failed: %1</source>
        <translation>La auditoría falló: %1</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="309"/>
        <source>%1, named by %2, weighed by %3</source>
        <translation>%1, nombradas por %2, ponderadas por %3</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="318"/>
        <source>Audit Areas</source>
        <translation>Áreas de la auditoría</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="319"/>
        <source>Polygon layers (*.shp *.gpkg *.geojson *.json *.fgb *.kml *.gml);;All files (*)</source>
        <translation>Capas de polígonos (*.shp *.gpkg *.geojson *.json *.fgb *.kml *.gml);;Todos los archivos (*)</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="331"/>
        <source>%1: no numeric attribute to weigh the areas by (e.g. a population field)</source>
        <translation>%1: ningún atributo numérico con el que ponderar las áreas (p. ej. un campo de población)</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="424"/>
        <source>Greedy, best start</source>
        <translation>Voraz, mejor inicio</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="424"/>
        <source>Greedy, random start</source>
        <translation>Voraz, inicio aleatorio</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="438"/>
        <source>Randomised planner (%1 %)</source>
        <translation>Planificador aleatorizado (%1 %)</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="442"/>
        <location filename="../app/studio/AuditDock.cpp" line="662"/>
        <location filename="../app/studio/AuditDock.cpp" line="664"/>
        <source>Deterministic plan</source>
        <translation>Plan determinista</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="447"/>
        <source>Randomised planner: %1</source>
        <translation>Planificador aleatorizado: %1</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="473"/>
        <source>runs</source>
        <translation>turnos</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="496"/>
        <source>Policies audited: %1</source>
        <translation>Políticas auditadas: %1</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="498"/>
        <source>Not audited: %1</source>
        <translation>No auditado: %1</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="505"/>
        <source>Auditing…</source>
        <translation>Auditando…</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="519"/>
        <source>Add runs files</source>
        <translation>Añadir archivos de turnos</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="519"/>
        <source>Runs files (*.json)</source>
        <translation>Archivos de turnos (*.json)</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="563"/>
        <source>equal time on every cell</source>
        <translation>igual tiempo en cada celda</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="573"/>
        <source>%1 (Gini %2)</source>
        <translation>%1 (Gini %2)</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="597"/>
        <source>%1, corrected</source>
        <translation>%1, corregida</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="613"/>
        <source>Coverage W%1</source>
        <translation>Cobertura W%1</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="667"/>
        <source>Randomised planner, targets 80–100 %</source>
        <translation>Planificador aleatorizado, objetivos 80–100 %</translation>
    </message>
    <message>
        <location filename="../app/studio/AuditDock.cpp" line="681"/>
        <source>target %1 %</source>
        <translation>objetivo %1 %</translation>
    </message>
</context>
<context>
    <name>patrol::studio::BackgroundLoader</name>
    <message>
        <location filename="../app/studio/BackgroundLoader.cpp" line="81"/>
        <source>Shown once the streets are loaded: they set the map&apos;s coordinate system</source>
        <translation>Se muestra cuando se cargan las calles: ellas fijan el sistema de coordenadas del mapa</translation>
    </message>
</context>
<context>
    <name>patrol::studio::BoundTableModel</name>
    <message>
        <location filename="../app/studio/BoundTableModel.cpp" line="32"/>
        <source>Planner</source>
        <translation>Planificador</translation>
    </message>
    <message>
        <location filename="../app/studio/BoundTableModel.cpp" line="33"/>
        <source>Upper bound</source>
        <translation>Cota superior</translation>
    </message>
    <message>
        <location filename="../app/studio/BoundTableModel.cpp" line="36"/>
        <source>Greedy</source>
        <translation>Voraz</translation>
    </message>
    <message>
        <location filename="../app/studio/BoundTableModel.cpp" line="38"/>
        <source>%1 L=%2</source>
        <translation>%1 L=%2</translation>
    </message>
    <message>
        <location filename="../app/studio/BoundTableModel.cpp" line="39"/>
        <source>%1: share of achievable</source>
        <translation>%1: fracción de lo alcanzable</translation>
    </message>
    <message>
        <location filename="../app/studio/BoundTableModel.cpp" line="45"/>
        <source>post-step</source>
        <translation>tras cada paso</translation>
    </message>
    <message>
        <location filename="../app/studio/BoundTableModel.cpp" line="47"/>
        <source>with starts</source>
        <translation>con los inicios</translation>
    </message>
    <message>
        <location filename="../app/studio/BoundTableModel.cpp" line="77"/>
        <source>n/a</source>
        <translation>n/d</translation>
    </message>
    <message>
        <location filename="../app/studio/BoundTableModel.cpp" line="87"/>
        <source>The best routes the planner found from the same starts</source>
        <translation>Las mejores rutas que encontró el planificador desde los mismos inicios</translation>
    </message>
    <message>
        <location filename="../app/studio/BoundTableModel.cpp" line="88"/>
        <source>No policy can cover more than this from the same starts</source>
        <translation>Ninguna política puede cubrir más que esto desde los mismos inicios</translation>
    </message>
    <message>
        <location filename="../app/studio/BoundTableModel.cpp" line="89"/>
        <source>The policy&apos;s W divided by the upper bound&apos;s W (1.000: the best possible)</source>
        <translation>La W de la política dividida por la W de la cota superior (1.000: lo mejor posible)</translation>
    </message>
    <message>
        <location filename="../app/studio/BoundTableModel.cpp" line="101"/>
        <source>Best possible</source>
        <translation>Lo mejor posible</translation>
    </message>
    <message>
        <location filename="../app/studio/BoundTableModel.cpp" line="102"/>
        <source>Counting</source>
        <translation>Conteo</translation>
    </message>
    <message>
        <location filename="../app/studio/BoundTableModel.cpp" line="103"/>
        <source>Start</source>
        <translation>Inicio</translation>
    </message>
    <message>
        <location filename="../app/studio/BoundTableModel.cpp" line="104"/>
        <source>N</source>
        <translation>N</translation>
    </message>
    <message>
        <location filename="../app/studio/BoundTableModel.cpp" line="109"/>
        <source>post-step: only the cells reached after a move count (trained policies); with starts: the start cells count too (the greedy)</source>
        <translation>tras cada paso: solo cuentan las celdas alcanzadas tras un movimiento (políticas entrenadas); con los inicios: también cuentan las celdas de inicio (la voraz)</translation>
    </message>
</context>
<context>
    <name>patrol::studio::ComparisonTableModel</name>
    <message>
        <location filename="../app/studio/ComparisonTableModel.cpp" line="57"/>
        <source>best</source>
        <translation>mejor</translation>
    </message>
    <message>
        <location filename="../app/studio/ComparisonTableModel.cpp" line="59"/>
        <source>random</source>
        <translation>aleatorio</translation>
    </message>
    <message>
        <location filename="../app/studio/ComparisonTableModel.cpp" line="61"/>
        <source>hybrid</source>
        <translation>híbrido</translation>
    </message>
    <message>
        <location filename="../app/studio/ComparisonTableModel.cpp" line="72"/>
        <source>n/a: Top_%1 is empty</source>
        <translation>n/d: Top_%1 está vacío</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/studio/ComparisonTableModel.cpp" line="74"/>
        <source>mean %1, sd %2, min %3, max %4 over %n episode(s)</source>
        <translation>
            <numerusform>media %1, desv. %2, mín. %3, máx. %4 en %n episodio</numerusform>
            <numerusform>media %1, desv. %2, mín. %3, máx. %4 en %n episodios</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/studio/ComparisonTableModel.cpp" line="82"/>
        <location filename="../app/studio/ComparisonTableModel.cpp" line="97"/>
        <source>Greedy</source>
        <translation>Voraz</translation>
    </message>
    <message>
        <location filename="../app/studio/ComparisonTableModel.cpp" line="87"/>
        <source>Randomised planner (%1 %)</source>
        <translation>Planificador aleatorizado (%1 %)</translation>
    </message>
    <message>
        <location filename="../app/studio/ComparisonTableModel.cpp" line="98"/>
        <source>Mix</source>
        <translation>Mezcla</translation>
    </message>
    <message>
        <location filename="../app/studio/ComparisonTableModel.cpp" line="106"/>
        <source>n/a</source>
        <translation>n/d</translation>
    </message>
    <message>
        <location filename="../app/studio/ComparisonTableModel.cpp" line="139"/>
        <source>Entropy of the visits over the zone cells (higher: less predictable routes)</source>
        <translation>Entropía de las visitas sobre las celdas de la zona (mayor: rutas menos predecibles)</translation>
    </message>
    <message>
        <location filename="../app/studio/ComparisonTableModel.cpp" line="161"/>
        <source>Method</source>
        <translation>Método</translation>
    </message>
    <message>
        <location filename="../app/studio/ComparisonTableModel.cpp" line="162"/>
        <source>LoS</source>
        <translation>LdV</translation>
    </message>
    <message>
        <location filename="../app/studio/ComparisonTableModel.cpp" line="163"/>
        <source>Start</source>
        <translation>Inicio</translation>
    </message>
    <message>
        <location filename="../app/studio/ComparisonTableModel.cpp" line="164"/>
        <source>N</source>
        <translation>N</translation>
    </message>
    <message>
        <location filename="../app/studio/ComparisonTableModel.cpp" line="165"/>
        <source>Entropy</source>
        <translation>Entropía</translation>
    </message>
    <message>
        <location filename="../app/studio/ComparisonTableModel.cpp" line="171"/>
        <source>Greedy baseline or trained policy</source>
        <translation>Referencia voraz o política entrenada</translation>
    </message>
    <message>
        <location filename="../app/studio/ComparisonTableModel.cpp" line="172"/>
        <source>Line of sight L of the policy (the greedy always sees L = 6)</source>
        <translation>Línea de visión L de la política (la voraz siempre ve L = 6)</translation>
    </message>
    <message>
        <location filename="../app/studio/ComparisonTableModel.cpp" line="173"/>
        <source>Start positions of the patrols</source>
        <translation>Posiciones iniciales de las patrullas</translation>
    </message>
    <message>
        <location filename="../app/studio/ComparisonTableModel.cpp" line="174"/>
        <source>Number of patrols</source>
        <translation>Número de patrullas</translation>
    </message>
    <message>
        <location filename="../app/studio/ComparisonTableModel.cpp" line="175"/>
        <source>Entropy of the routes, to 2 decimals</source>
        <translation>Entropía de las rutas, con 2 decimales</translation>
    </message>
    <message>
        <location filename="../app/studio/ComparisonTableModel.cpp" line="177"/>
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
        <location filename="../app/studio/CrimeFilterPanel.cpp" line="171"/>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <location filename="../app/studio/CrimeFilterPanel.cpp" line="176"/>
        <source>%1 (not in the data)</source>
        <translation>%1 (no está en los datos)</translation>
    </message>
    <message>
        <location filename="../app/studio/CrimeFilterPanel.cpp" line="203"/>
        <source>No crimes loaded yet: open a crimes file to filter them by type or date.</source>
        <translation>Aún no hay delitos cargados: abra un archivo de delitos para filtrarlos por tipo o fecha.</translation>
    </message>
    <message>
        <location filename="../app/studio/CrimeFilterPanel.cpp" line="207"/>
        <source>The crimes have no type field; a date range still applies when they have dates.</source>
        <translation>Los delitos no tienen campo de tipo; un intervalo de fechas se aplica igualmente si tienen fechas.</translation>
    </message>
    <message>
        <location filename="../app/studio/CrimeFilterPanel.cpp" line="213"/>
        <source>all types</source>
        <translation>todos los tipos</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/studio/CrimeFilterPanel.cpp" line="213"/>
        <source>%n type(s)</source>
        <translation>
            <numerusform>%n tipo</numerusform>
            <numerusform>%n tipos</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/studio/CrimeFilterPanel.cpp" line="215"/>
        <source>all types (none checked: a filter must keep at least one type)</source>
        <translation>todos los tipos (ninguno marcado: un filtro debe conservar al menos un tipo)</translation>
    </message>
    <message>
        <location filename="../app/studio/CrimeFilterPanel.cpp" line="216"/>
        <source>any date</source>
        <translation>cualquier fecha</translation>
    </message>
    <message>
        <location filename="../app/studio/CrimeFilterPanel.cpp" line="218"/>
        <source>%1 to %2</source>
        <translation>del %1 al %2</translation>
    </message>
    <message>
        <location filename="../app/studio/CrimeFilterPanel.cpp" line="220"/>
        <source>from %1</source>
        <translation>desde el %1</translation>
    </message>
    <message>
        <location filename="../app/studio/CrimeFilterPanel.cpp" line="222"/>
        <source>up to %1</source>
        <translation>hasta el %1</translation>
    </message>
    <message>
        <location filename="../app/studio/CrimeFilterPanel.cpp" line="223"/>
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
    <name>patrol::studio::DataImporter</name>
    <message>
        <location filename="../app/studio/DataImporter.cpp" line="55"/>
        <source>Open %1: the file %2 has no layer</source>
        <translation>Abrir %1: el archivo %2 no tiene ninguna capa</translation>
    </message>
    <message>
        <location filename="../app/studio/DataImporter.cpp" line="68"/>
        <source>Open %1: the file %2 has no layer of that geometry</source>
        <translation>Abrir %1: el archivo %2 no tiene ninguna capa de esa geometría</translation>
    </message>
    <message>
        <location filename="../app/studio/DataImporter.cpp" line="135"/>
        <source>Open streets: the file %1 does not exist</source>
        <translation>Abrir calles: el archivo %1 no existe</translation>
    </message>
    <message>
        <location filename="../app/studio/DataImporter.cpp" line="140"/>
        <source>streets</source>
        <translation>calles</translation>
    </message>
    <message>
        <location filename="../app/studio/DataImporter.cpp" line="200"/>
        <source>Open crimes: the file %1 does not exist</source>
        <translation>Abrir delitos: el archivo %1 no existe</translation>
    </message>
    <message>
        <location filename="../app/studio/DataImporter.cpp" line="207"/>
        <source>crimes</source>
        <translation>delitos</translation>
    </message>
    <message>
        <location filename="../app/studio/DataImporter.cpp" line="39"/>
        <source>no driver recognises it</source>
        <translation>ningún controlador lo reconoce</translation>
    </message>
    <message>
        <location filename="../app/studio/DataImporter.cpp" line="40"/>
        <source>%1: %2 is not a map file that PatrolStudio can read (GDAL: %3)</source>
        <translation>%1: %2 no es un archivo de mapa que PatrolStudio pueda leer (GDAL: %3)</translation>
    </message>
    <message>
        <location filename="../app/studio/DataImporter.cpp" line="42"/>
        <location filename="../app/studio/DataImporter.cpp" line="124"/>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <location filename="../app/studio/DataImporter.cpp" line="49"/>
        <source>Open %1</source>
        <translation>Abrir %1</translation>
    </message>
    <message>
        <location filename="../app/studio/DataImporter.cpp" line="79"/>
        <source>Open streets</source>
        <translation>Abrir calles</translation>
    </message>
    <message>
        <location filename="../app/studio/DataImporter.cpp" line="79"/>
        <source>Open crimes</source>
        <translation>Abrir delitos</translation>
    </message>
    <message>
        <location filename="../app/studio/DataImporter.cpp" line="85"/>
        <source>%1: the file %2 has no layer “%3”</source>
        <translation>%1: el archivo %2 no tiene ninguna capa «%3»</translation>
    </message>
    <message>
        <location filename="../app/studio/DataImporter.cpp" line="91"/>
        <source>Open streets: the layer “%1” of %2 holds points, not street lines. If these are crimes, open them with File &gt; Open Crimes.</source>
        <translation>Abrir calles: la capa «%1» de %2 contiene puntos, no líneas de calles. Si son delitos, ábralos con Archivo &gt; Abrir delitos.</translation>
    </message>
    <message>
        <location filename="../app/studio/DataImporter.cpp" line="99"/>
        <source>Open crimes: the layer “%1” of %2 holds lines, not crime points. If these are streets, open them with File &gt; Open Streets.</source>
        <translation>Abrir delitos: la capa «%1» de %2 contiene líneas, no puntos de delitos. Si son calles, ábralas con Archivo &gt; Abrir calles.</translation>
    </message>
    <message>
        <location filename="../app/studio/DataImporter.cpp" line="106"/>
        <source>Open streets: the layer “%1” of %2 holds polygons, not street lines. If it is a zone outline, import it with Zone &gt; Import Zones.</source>
        <translation>Abrir calles: la capa «%1» de %2 contiene polígonos, no líneas de calles. Si es el contorno de una zona, impórtelo con Zona &gt; Importar zonas.</translation>
    </message>
    <message>
        <location filename="../app/studio/DataImporter.cpp" line="108"/>
        <source>Open crimes: the layer “%1” of %2 holds polygons, not crime points. If it is a zone outline, import it with Zone &gt; Import Zones.</source>
        <translation>Abrir delitos: la capa «%1» de %2 contiene polígonos, no puntos de delitos. Si es el contorno de una zona, impórtelo con Zona &gt; Importar zonas.</translation>
    </message>
    <message>
        <location filename="../app/studio/DataImporter.cpp" line="113"/>
        <source>%1: the layer “%2” of %3 has no geometry</source>
        <translation>%1: la capa «%2» de %3 no tiene geometría</translation>
    </message>
    <message>
        <location filename="../app/studio/DataImporter.cpp" line="127"/>
        <source>Open streets: the layer “%1” of %2 holds no street lines (LineString or MultiLineString).</source>
        <translation>Abrir calles: la capa «%1» de %2 no contiene líneas de calles (LineString o MultiLineString).</translation>
    </message>
    <message>
        <location filename="../app/studio/DataImporter.cpp" line="128"/>
        <source>Open crimes: the layer “%1” of %2 holds no crime points (Point or MultiPoint).</source>
        <translation>Abrir delitos: la capa «%1» de %2 no contiene puntos de delitos (Point o MultiPoint).</translation>
    </message>
    <message>
        <location filename="../app/studio/DataImporter.cpp" line="170"/>
        <location filename="../app/studio/DataImporter.cpp" line="188"/>
        <source>Road types: open the streets first</source>
        <translation>Tipos de vía: abra primero las calles</translation>
    </message>
    <message>
        <location filename="../app/studio/DataImporter.cpp" line="239"/>
        <source>Dropped file</source>
        <translation>Archivo soltado</translation>
    </message>
    <message>
        <location filename="../app/studio/DataImporter.cpp" line="255"/>
        <source>dropped file</source>
        <translation>archivo soltado</translation>
    </message>
    <message>
        <location filename="../app/studio/DataImporter.cpp" line="275"/>
        <source>Dropped file %1: no line, point or polygon layer</source>
        <translation>Archivo soltado %1: no tiene capa de líneas, puntos ni polígonos</translation>
    </message>
    <message>
        <location filename="../app/studio/DataImporter.cpp" line="283"/>
        <source>zones</source>
        <translation>zonas</translation>
    </message>
    <message>
        <location filename="../app/studio/DataImporter.cpp" line="306"/>
        <source>Open Streets</source>
        <translation>Abrir calles</translation>
    </message>
    <message>
        <location filename="../app/studio/DataImporter.cpp" line="307"/>
        <source>Vector files (*.shp *.gpkg *.geojson *.json *.osm *.osm.bz2 *.pbf *.fgb *.kml *.gml);;All files (*)</source>
        <translation>Archivos vectoriales (*.shp *.gpkg *.geojson *.json *.osm *.osm.bz2 *.pbf *.fgb *.kml *.gml);;Todos los archivos (*)</translation>
    </message>
    <message>
        <location filename="../app/studio/DataImporter.cpp" line="315"/>
        <source>Open Crimes</source>
        <translation>Abrir delitos</translation>
    </message>
    <message>
        <location filename="../app/studio/DataImporter.cpp" line="316"/>
        <source>Point layers and tables (*.shp *.gpkg *.geojson *.json *.csv *.tsv *.fgb *.kml *.gml);;All files (*)</source>
        <translation>Capas de puntos y tablas (*.shp *.gpkg *.geojson *.json *.csv *.tsv *.fgb *.kml *.gml);;Todos los archivos (*)</translation>
    </message>
    <message>
        <location filename="../app/studio/DataImporter.cpp" line="328"/>
        <source>Import Zone</source>
        <translation>Importar zona</translation>
    </message>
    <message>
        <location filename="../app/studio/DataImporter.cpp" line="329"/>
        <source>Polygon layers (*.geojson *.json *.gpkg *.shp *.fgb *.kml);;All files (*)</source>
        <translation>Capas de polígonos (*.geojson *.json *.gpkg *.shp *.fgb *.kml);;Todos los archivos (*)</translation>
    </message>
</context>
<context>
    <name>patrol::studio::EvaluationDock</name>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="55"/>
        <source>Evaluation</source>
        <translation>Evaluación</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="68"/>
        <source>Episodes S per evaluation (the greedy from the best start is deterministic and runs once)</source>
        <translation>Episodios S por evaluación (la voraz desde el mejor inicio es determinista y se ejecuta una vez)</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="69"/>
        <source>&amp;Episodes:</source>
        <translation>&amp;Episodios:</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="72"/>
        <source>best</source>
        <translation>mejor</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="73"/>
        <source>random</source>
        <translation>aleatorio</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="74"/>
        <source>both</source>
        <translation>ambos</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="75"/>
        <source>Start positions: the N highest-σ cells, random cells, or one row of each</source>
        <translation>Posiciones iniciales: las N celdas de mayor σ, celdas aleatorias, o una fila de cada una</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="76"/>
        <source>&amp;Start:</source>
        <translation>&amp;Inicio:</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="81"/>
        <source>Number of patrols N</source>
        <translation>Número de patrullas N</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="82"/>
        <source>&amp;Patrols (N):</source>
        <translation>&amp;Patrullas (N):</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="87"/>
        <source>Line of sight L of the trained policy (the greedy always sees L = 6)</source>
        <translation>Línea de visión L de la política entrenada (la voraz siempre ve L = 6)</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="88"/>
        <source>&amp;Line of sight (L):</source>
        <translation>&amp;Línea de visión (L):</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="91"/>
        <source>The project&apos;s training runs: choosing one evaluates it with its own start mode, N and L</source>
        <translation>Los entrenamientos del proyecto: al elegir uno se evalúa con su propio modo de inicio, N y L</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="94"/>
        <location filename="../app/studio/EvaluationDock.cpp" line="477"/>
        <source>None (greedy only)</source>
        <translation>Ninguno (solo voraz)</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="95"/>
        <source>&amp;Project run:</source>
        <translation>Entrenamiento del &amp;proyecto:</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="101"/>
        <source>greedy only</source>
        <translation>solo voraz</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="102"/>
        <source>Folder of a trained run (patrol train --out); empty: the greedy baseline only</source>
        <translation>Carpeta de un entrenamiento (patrol train --out); vacía: solo la referencia voraz</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="104"/>
        <source>Browse…</source>
        <translation>Examinar…</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="107"/>
        <source>&amp;Trained run:</source>
        <translation>En&amp;trenamiento:</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="110"/>
        <source>Best evaluation (best.pt)</source>
        <translation>Mejor evaluación (best.pt)</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="112"/>
        <source>Evaluate the run&apos;s checkpoint of its best periodic evaluation during training instead of its latest checkpoint</source>
        <translation>Evalúa el punto de control de la mejor evaluación periódica del entrenamiento en lugar del último punto de control</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="115"/>
        <source>Planner and upper bound</source>
        <translation>Planificador y cota superior</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="117"/>
        <source>Also plan the best routes from the same starts and prove an upper bound on W: each policy is then shown as a share of the achievable</source>
        <translation>Planificar también las mejores rutas desde los mismos inicios y demostrar una cota superior de W: cada política se muestra entonces como fracción de lo alcanzable</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="121"/>
        <source>Also draw each episode&apos;s routes from a mix of near-optimal plans, as unpredictable as the target coverage allows (a row &quot;Randomised planner&quot;)</source>
        <translation>Sortear también las rutas de cada episodio de una mezcla de planes casi óptimos, tan imprevisible como permita la cobertura objetivo (una fila «Planificador aleatorizado»)</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="123"/>
        <source>Tar&amp;get coverage:</source>
        <translation>Co&amp;bertura objetivo:</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="131"/>
        <source>E&amp;valuate</source>
        <translation>E&amp;valuar</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="133"/>
        <source>Cancel</source>
        <translation>Cancelar</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="135"/>
        <source>Clear</source>
        <translation>Vaciar</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="136"/>
        <source>Remove every row of the comparison table</source>
        <translation>Quitar todas las filas de la tabla comparativa</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="161"/>
        <source>Coverage index W</source>
        <translation>Índice de cobertura W</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="190"/>
        <source>Export:</source>
        <translation>Exportar:</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="192"/>
        <source>CSV…</source>
        <translation>CSV…</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="193"/>
        <source>Markdown…</source>
        <translation>Markdown…</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="194"/>
        <source>LaTeX…</source>
        <translation>LaTeX…</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="218"/>
        <source>Evaluation canceled</source>
        <translation>Evaluación cancelada</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="299"/>
        <source>Randomised planner: %1</source>
        <translation>Planificador aleatorizado: %1</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="305"/>
        <source>Evaluating…</source>
        <translation>Evaluando…</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="224"/>
        <source>Evaluation failed: %1</source>
        <translation>La evaluación falló: %1</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/studio/EvaluationDock.cpp" line="297"/>
        <source>%n row(s) added</source>
        <translation>
            <numerusform>%n fila añadida</numerusform>
            <numerusform>%n filas añadidas</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="482"/>
        <source>%1 · %2 N %3 L %4</source>
        <translation>%1 · %2 N %3 L %4</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="513"/>
        <source>Trained run folder</source>
        <translation>Carpeta del entrenamiento</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="525"/>
        <source>The comparison table is empty: evaluate first</source>
        <translation>La tabla comparativa está vacía: evalúe primero</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="534"/>
        <source>Exported to %1</source>
        <translation>Exportado a %1</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="545"/>
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="549"/>
        <source>Markdown (*.md)</source>
        <translation>Markdown (*.md)</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="553"/>
        <source>LaTeX (*.tex)</source>
        <translation>LaTeX (*.tex)</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="557"/>
        <location filename="../app/studio/EvaluationDock.cpp" line="564"/>
        <source>Export comparison table</source>
        <translation>Exportar tabla comparativa</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="584"/>
        <source>%1, %2, N=%3</source>
        <translation>%1, %2, N=%3</translation>
    </message>
    <message>
        <location filename="../app/studio/EvaluationDock.cpp" line="585"/>
        <source>%1 L=%2, %3, N=%4</source>
        <translation>%1 L=%2, %3, N=%4</translation>
    </message>
</context>
<context>
    <name>patrol::studio::HelpWindow</name>
    <message>
        <location filename="../app/studio/HelpWindow.cpp" line="22"/>
        <source>PatrolStudio User Guide</source>
        <translation>Guía del usuario de PatrolStudio</translation>
    </message>
    <message>
        <location filename="../app/studio/HelpWindow.cpp" line="37"/>
        <source>&lt;p&gt;The user guide is not installed: %1 cannot be read.&lt;/p&gt;</source>
        <translation>&lt;p&gt;La guía del usuario no está instalada: no se puede leer %1.&lt;/p&gt;</translation>
    </message>
</context>
<context>
    <name>patrol::studio::LayersDock</name>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="28"/>
        <source>Heat map (σ)</source>
        <translation>Mapa de calor (σ)</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="29"/>
        <source>Streets</source>
        <translation>Calles</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="30"/>
        <source>Graph edges</source>
        <translation>Aristas del grafo</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="31"/>
        <source>Crimes</source>
        <translation>Delitos</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="32"/>
        <source>Top-ψ cells</source>
        <translation>Celdas top-ψ</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="33"/>
        <source>Zones</source>
        <translation>Zonas</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="34"/>
        <source>Dosage (patrol share / crime share)</source>
        <translation>Dosis (parte de patrulla / parte del delito)</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="35"/>
        <source>Observer exposure</source>
        <translation>Exposición al observador</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="47"/>
        <source>Layers</source>
        <translation>Capas</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="64"/>
        <source>Opacity of the selected layer</source>
        <translation>Opacidad de la capa seleccionada</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="65"/>
        <source>&amp;Opacity:</source>
        <translation>&amp;Opacidad:</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="66"/>
        <source>&amp;Log scale</source>
        <translation>Escala &amp;logarítmica</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="67"/>
        <source>Colour the heat map by log(1 + σ)</source>
        <translation>Colorea el mapa de calor según log(1 + σ)</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="68"/>
        <source>Heat map:</source>
        <translation>Mapa de calor:</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="69"/>
        <source>Show over the &amp;grid</source>
        <translation>Mostrar sobre la &amp;cuadrícula</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="70"/>
        <source>Draw the crime points on top of a built grid as well (they are always shown before)</source>
        <translation>Dibujar los puntos de delito también sobre una cuadrícula construida (antes de construirla siempre se muestran)</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="71"/>
        <source>Crimes:</source>
        <translation>Delitos:</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="74"/>
        <source>How many cells of highest σ the top-ψ layer outlines</source>
        <translation>Cuántas celdas de mayor σ resalta la capa top-ψ</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="75"/>
        <source>Top &amp;ψ:</source>
        <translation>Top &amp;ψ:</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="78"/>
        <source>&lt;b&gt;Background layers&lt;/b&gt;</source>
        <translation>&lt;b&gt;Capas de fondo&lt;/b&gt;</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="79"/>
        <source>Rasters are drawn under the heat map, vector layers over it</source>
        <translation>Los ráster se dibujan bajo el mapa de calor y las capas vectoriales sobre él</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="84"/>
        <source>Rasters (GeoTIFF, MBTiles, GeoPackage tiles) and tile services, drawn under the heat map, and extra vector layers (schools, pumps), drawn over it; the top row is drawn on top</source>
        <translation>Ráster (GeoTIFF, MBTiles, teselas de GeoPackage) y servicios de teselas, dibujados bajo el mapa de calor, y capas vectoriales adicionales (escuelas, bombas de agua), dibujadas sobre él; la fila de arriba se dibuja encima</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="87"/>
        <source>A&amp;dd…</source>
        <translation>&amp;Añadir…</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="88"/>
        <source>Add a raster or vector file as a background layer</source>
        <translation>Añadir un archivo ráster o vectorial como capa de fondo</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="89"/>
        <source>&amp;Tiles…</source>
        <translation>&amp;Teselas…</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="90"/>
        <source>Add an XYZ tile service ({z}/{x}/{y} URL) or a GDAL WMS connection (needs a network connection)</source>
        <translation>Añadir un servicio de teselas XYZ (URL con {z}/{x}/{y}) o una conexión WMS de GDAL (necesita conexión a la red)</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="91"/>
        <source>Remove</source>
        <translation>Quitar</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="94"/>
        <source>Draw the selected background layer higher</source>
        <translation>Dibujar más arriba la capa de fondo seleccionada</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="95"/>
        <source>Move up</source>
        <translation>Subir</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="98"/>
        <source>Draw the selected background layer lower</source>
        <translation>Dibujar más abajo la capa de fondo seleccionada</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="99"/>
        <source>Move down</source>
        <translation>Bajar</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="107"/>
        <source>Opacity of the selected background layer</source>
        <translation>Opacidad de la capa de fondo seleccionada</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="108"/>
        <source>Colour…</source>
        <translation>Color…</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="109"/>
        <source>Colour of the selected vector layer&apos;s features</source>
        <translation>Color de los elementos de la capa vectorial seleccionada</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="110"/>
        <source>Op&amp;acity:</source>
        <translation>Opacida&amp;d:</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="111"/>
        <source>Features:</source>
        <translation>Elementos:</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="250"/>
        <source>Reading…</source>
        <translation>Leyendo…</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="318"/>
        <source>Add Background Layer</source>
        <translation>Añadir capa de fondo</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="319"/>
        <source>Map files (*.tif *.tiff *.mbtiles *.gpkg *.jp2 *.vrt *.xml *.shp *.geojson *.json *.kml *.gml *.osm *.bz2);;All files (*)</source>
        <translation>Archivos de mapa (*.tif *.tiff *.mbtiles *.gpkg *.jp2 *.vrt *.xml *.shp *.geojson *.json *.kml *.gml *.osm *.bz2);;Todos los archivos (*)</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="329"/>
        <source>Add Tile Service</source>
        <translation>Añadir servicio de teselas</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="330"/>
        <source>An XYZ tile URL with {z}, {x} and {y}, for example
https://tile.openstreetmap.org/{z}/{x}/{y}.png,
or a GDAL connection (&quot;WMS:https://…&quot;). Tiles are fetched over the network.</source>
        <translation>Una URL de teselas XYZ con {z}, {x} y {y}, por ejemplo
https://tile.openstreetmap.org/{z}/{x}/{y}.png,
o una conexión de GDAL (&quot;WMS:https://…&quot;). Las teselas se descargan por la red.</translation>
    </message>
    <message>
        <location filename="../app/studio/LayersDock.cpp" line="343"/>
        <source>Feature Colour</source>
        <translation>Color de los elementos</translation>
    </message>
</context>
<context>
    <name>patrol::studio::MainWindow</name>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="167"/>
        <source>History</source>
        <translation>Historial</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="170"/>
        <source>&lt;opened project&gt;</source>
        <translation>&lt;proyecto abierto&gt;</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="226"/>
        <source>Report written: %1 and %2</source>
        <translation>Informe escrito: %1 y %2</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="261"/>
        <source>Move vertex %1</source>
        <translation>Mover el vértice %1</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="264"/>
        <source>Insert vertex %1</source>
        <translation>Insertar el vértice %1</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="407"/>
        <source>PatrolStudio projects (*.patrolproj)</source>
        <translation>Proyectos de PatrolStudio (*.patrolproj)</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="406"/>
        <source>Save Project</source>
        <translation>Guardar proyecto</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="387"/>
        <source>New Synthetic City</source>
        <translation>Nueva ciudad sintética</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="387"/>
        <source>%1 already holds “%2”. Replace it?</source>
        <translation>%1 ya contiene «%2». ¿Reemplazarlo?</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="515"/>
        <source>The language changes the next time PatrolStudio starts</source>
        <translation>El idioma cambiará la próxima vez que se inicie PatrolStudio</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="537"/>
        <source>A run is training. Close anyway?
It stops at its last checkpoint, and Resume in the Runs panel continues it.</source>
        <translation>Hay un entrenamiento en curso. ¿Cerrar de todos modos?
Se detendrá en su último punto de control, y Reanudar en el panel Entrenamientos lo continuará.</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="206"/>
        <source>Recover Project</source>
        <translation>Recuperar proyecto</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="207"/>
        <source>PatrolStudio did not close normally while “%1” had unsaved changes.
Recover them from the autosave of %2?</source>
        <translation>PatrolStudio no se cerró con normalidad cuando «%1» tenía cambios sin guardar.
¿Recuperarlos del autoguardado de %2?</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="398"/>
        <source>Save the changes to the project first?</source>
        <translation>¿Guardar antes los cambios del proyecto?</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="406"/>
        <source>project.patrolproj</source>
        <translation>proyecto.patrolproj</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="421"/>
        <source>PatrolStudio map</source>
        <translation>Mapa de PatrolStudio</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="424"/>
        <source>map export %1: the file cannot be written</source>
        <translation>exportación del mapa %1: no se puede escribir el archivo</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="438"/>
        <source>map export %1: the file cannot be written (use .png or .svg)</source>
        <translation>exportación del mapa %1: no se puede escribir el archivo (use .png o .svg)</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="442"/>
        <source>Exported %1</source>
        <translation>Exportado %1</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="465"/>
        <source>Writing the report %1…</source>
        <translation>Escribiendo el informe %1…</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="398"/>
        <location filename="../app/studio/MainWindow.cpp" line="492"/>
        <location filename="../app/studio/MainWindow.cpp" line="536"/>
        <source>PatrolStudio</source>
        <translation>PatrolStudio</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="483"/>
        <source>Untitled</source>
        <translation>Sin título</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="484"/>
        <source>%1%2 — PatrolStudio</source>
        <translation>%1%2 — PatrolStudio</translation>
    </message>
    <message>
        <location filename="../app/studio/MainWindow.cpp" line="197"/>
        <source>Locate the %1 file %2</source>
        <translation>Localice el archivo de %1 %2</translation>
    </message>
</context>
<context>
    <name>patrol::studio::ObservationBoxWidget</name>
    <message>
        <location filename="../app/studio/ObservationBoxWidget.cpp" line="19"/>
        <source>The patrol&apos;s observation window: in each cell the remaining crimes round(σ / visits) above and the visits below; hatched: no cell, grey: outside the zone; the centre is the patrol&apos;s own cell</source>
        <translation>La ventana de observación de la patrulla: en cada celda, arriba los delitos restantes round(σ / visitas) y abajo las visitas; rayado: sin celda; gris: fuera de la zona; el centro es la celda de la propia patrulla</translation>
    </message>
    <message>
        <location filename="../app/studio/ObservationBoxWidget.cpp" line="57"/>
        <source>aux</source>
        <translation>aux</translation>
    </message>
    <message>
        <location filename="../app/studio/ObservationBoxWidget.cpp" line="63"/>
        <source>Top: crimes left, round(σ / visits) · bottom: visits so far</source>
        <translation>Arriba: delitos restantes, round(σ / visitas) · abajo: visitas hasta ahora</translation>
    </message>
    <message>
        <location filename="../app/studio/ObservationBoxWidget.cpp" line="140"/>
        <source>Select a patrol to see its observation window</source>
        <translation>Seleccione una patrulla para ver su ventana de observación</translation>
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
    <name>patrol::studio::RandomisedPlannerControls</name>
    <message>
        <location filename="../app/studio/RandomisedPlannerControls.cpp" line="17"/>
        <source>Randomised planner</source>
        <translation>Planificador aleatorizado</translation>
    </message>
    <message>
        <location filename="../app/studio/RandomisedPlannerControls.cpp" line="26"/>
        <source>Target coverage: the share of the best possible coverage (the planner&apos;s bound) that the mix must keep on average</source>
        <translation>Cobertura objetivo: la fracción de la mejor cobertura posible (la cota del planificador) que la mezcla debe mantener en promedio</translation>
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
    <name>patrol::studio::ReplayDock</name>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="88"/>
        <source>Replay</source>
        <translation>Reproducción</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="95"/>
        <source>Episode</source>
        <translation>Episodio</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="104"/>
        <location filename="../app/studio/ReplayDock.cpp" line="664"/>
        <source>Greedy baseline</source>
        <translation>Referencia voraz</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="105"/>
        <source>Replay the greedy baseline or a trained run of the project</source>
        <translation>Reproducir la referencia voraz o un entrenamiento del proyecto</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="106"/>
        <source>&amp;Policy:</source>
        <translation>&amp;Política:</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="109"/>
        <source>random</source>
        <translation>aleatorio</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="110"/>
        <source>best</source>
        <translation>mejor</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="111"/>
        <source>Start positions: random zone cells, or the N highest-σ cells</source>
        <translation>Posiciones iniciales: celdas aleatorias de la zona, o las N celdas de mayor σ</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="112"/>
        <source>&amp;Start:</source>
        <translation>&amp;Inicio:</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="117"/>
        <source>Number of patrols N of the greedy (a trained run has its own)</source>
        <translation>Número de patrullas N de la voraz (un entrenamiento tiene el suyo)</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="118"/>
        <source>&amp;N:</source>
        <translation>&amp;N:</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="123"/>
        <source>Seed S of the evaluation (as patrol evaluate --seed)</source>
        <translation>Semilla S de la evaluación (como patrol evaluate --seed)</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="126"/>
        <source>S&amp;eed:</source>
        <translation>S&amp;emilla:</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="130"/>
        <source>Episode k of that evaluation (episode k draws from seed S + k)</source>
        <translation>Episodio k de esa evaluación (el episodio k se sortea con la semilla S + k)</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="131"/>
        <source>E&amp;pisode:</source>
        <translation>Epi&amp;sodio:</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="133"/>
        <source>Best evaluation (best.pt)</source>
        <translation>Mejor evaluación (best.pt)</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="135"/>
        <source>Replay the run&apos;s checkpoint of its best periodic evaluation during training instead of its latest checkpoint</source>
        <translation>Reproduce el punto de control de la mejor evaluación periódica del entrenamiento en lugar del último punto de control</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="138"/>
        <source>Sho&amp;w episode</source>
        <translation>&amp;Mostrar episodio</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="150"/>
        <source>Step back</source>
        <translation>Paso atrás</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="154"/>
        <location filename="../app/studio/ReplayDock.cpp" line="730"/>
        <source>Play</source>
        <translation>Reproducir</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="156"/>
        <source>Play or pause the episode</source>
        <translation>Reproducir o pausar el episodio</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="160"/>
        <source>Step forward</source>
        <translation>Paso adelante</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="165"/>
        <source>%1 steps/s</source>
        <translation>%1 pasos/s</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="167"/>
        <source>Playback speed</source>
        <translation>Velocidad de reproducción</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="180"/>
        <source>Timeline: one step is 10 minutes of the shift</source>
        <translation>Línea de tiempo: un paso son 10 minutos del turno</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="190"/>
        <source>Clock time at which the shift starts</source>
        <translation>Hora a la que empieza el turno</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="194"/>
        <source>Date of the shift, for the times in the exported routes (local time of this computer)</source>
        <translation>Fecha del turno, para las horas de las rutas exportadas (hora local de este ordenador)</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="200"/>
        <source>shift starts</source>
        <translation>inicio del turno</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="211"/>
        <source>Top %1 %</source>
        <translation>Top %1 %</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="213"/>
        <source>The ψ % cells of highest σ, outlined on the map (solid once visited)</source>
        <translation>El ψ % de celdas de mayor σ, resaltadas en el mapa (con trazo continuo una vez visitadas)</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="219"/>
        <source> steps</source>
        <translation> pasos</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="220"/>
        <source>Length of the fading trails</source>
        <translation>Longitud de las estelas que se desvanecen</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="224"/>
        <source>Trail:</source>
        <translation>Estela:</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="233"/>
        <source>Select a patrol (or click its marker on the map) to see what it observes</source>
        <translation>Seleccione una patrulla (o haga clic en su marcador en el mapa) para ver lo que observa</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="243"/>
        <source>Action mask</source>
        <translation>Máscara de acciones</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="246"/>
        <source>NW</source>
        <translation>NO</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="246"/>
        <source>N</source>
        <translation>N</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="246"/>
        <source>NE</source>
        <translation>NE</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="246"/>
        <source>W</source>
        <translation>O</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="246"/>
        <source>stay</source>
        <translation>quieto</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="246"/>
        <source>E</source>
        <translation>E</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="246"/>
        <source>SW</source>
        <translation>SO</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="246"/>
        <source>S</source>
        <translation>S</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="246"/>
        <source>SE</source>
        <translation>SE</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="257"/>
        <source>Last reward</source>
        <translation>Última recompensa</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="259"/>
        <source>Ratio (σ/vis)/η:</source>
        <translation>Razón (σ/vis)/η:</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="259"/>
        <source>Exploration bonus:</source>
        <translation>Bonificación por exploración:</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="259"/>
        <location filename="../app/studio/ReplayDock.cpp" line="832"/>
        <source>Low-interest penalty:</source>
        <translation>Penalización por bajo interés:</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="259"/>
        <source>Own reward R′:</source>
        <translation>Recompensa propia R′:</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="260"/>
        <source>Cooperative sum ΣR′:</source>
        <translation>Suma cooperativa ΣR′:</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="260"/>
        <source>Reward R = R′ + ΣR′:</source>
        <translation>Recompensa R = R′ + ΣR′:</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="281"/>
        <source>Export:</source>
        <translation>Exportar:</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="283"/>
        <source>Frame…</source>
        <translation>Fotograma…</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="284"/>
        <source>Frames…</source>
        <translation>Fotogramas…</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="285"/>
        <source>Routes…</source>
        <translation>Rutas…</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="293"/>
        <source>The current frame as PNG or SVG</source>
        <translation>El fotograma actual como PNG o SVG</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="294"/>
        <source>The whole episode as PNG frames (frame_000.png …) in a folder</source>
        <translation>El episodio completo como fotogramas PNG (frame_000.png …) en una carpeta</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="295"/>
        <source>The routes as GeoJSON, GPX or GeoPackage lines in lon/lat, with per-step times</source>
        <translation>Las rutas como líneas GeoJSON, GPX o GeoPackage en lon/lat, con la hora de cada paso</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="296"/>
        <source>along the streets</source>
        <translation>por las calles</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="298"/>
        <source>Exported route lines run along the street that joins each pair of cells, not straight from cell centre to cell centre</source>
        <translation>Las líneas de ruta exportadas siguen la calle que une cada par de celdas, no van en línea recta de centro a centro de celda</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="337"/>
        <source>frames export %1: canceled</source>
        <translation>exportación de fotogramas %1: cancelada</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="447"/>
        <source>Randomised planner (%1 %)</source>
        <translation>Planificador aleatorizado (%1 %)</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="449"/>
        <location filename="../app/studio/ReplayDock.cpp" line="559"/>
        <source>Trained: %1</source>
        <translation>Entrenado: %1</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="494"/>
        <source>t = %1 · %2 h %3 min into the shift (%4)</source>
        <translation>t = %1 · %2 h %3 min de turno (%4)</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="506"/>
        <source>Top %1 %: no episode</source>
        <translation>Top %1 %: sin episodio</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="507"/>
        <source>Top %1 %: %2 / %3 visited</source>
        <translation>Top %1 %: %2 / %3 visitadas</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="545"/>
        <source>Replay: build a grid first</source>
        <translation>Reproducción: construya primero una cuadrícula</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="572"/>
        <source>Replay: no randomised plan yet: evaluate with the randomised planner first</source>
        <translation>Reproducción: aún no hay plan aleatorizado: evalúe primero con el planificador aleatorizado</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="573"/>
        <source>Replay: no plan yet: evaluate with the planner first</source>
        <translation>Reproducción: aún no hay plan; evalúe primero con el planificador</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/studio/ReplayDock.cpp" line="579"/>
        <source>Replay: the plan has %n episode(s)</source>
        <translation>
            <numerusform>Reproducción: el plan tiene %n episodio</numerusform>
            <numerusform>Reproducción: el plan tiene %n episodios</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="594"/>
        <source>Computing the episode…</source>
        <translation>Calculando el episodio…</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="588"/>
        <location filename="../app/studio/ReplayDock.cpp" line="637"/>
        <source>Replay failed: %1</source>
        <translation>La reproducción falló: %1</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="429"/>
        <source>Planner: ψ %1 %, %2, %3 start</source>
        <translation>Planificador: ψ %1 %, %2, inicio: %3</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="665"/>
        <source>%1, %2 start, N = %3, L = %4, episode %5</source>
        <translation>%1, inicio %2, N = %3, L = %4, episodio %5</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="718"/>
        <source>Pause</source>
        <translation>Pausar</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="790"/>
        <source> (outside the zone)</source>
        <translation> (fuera de la zona)</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="802"/>
        <source>Select a patrol to see its observation window, action mask and reward.</source>
        <translation>Seleccione una patrulla para ver su ventana de observación, su máscara de acciones y su recompensa.</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="822"/>
        <source> — outside the zone</source>
        <translation> — fuera de la zona</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="830"/>
        <source>available</source>
        <translation>disponible</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="830"/>
        <source>masked: no street that way</source>
        <translation>enmascarada: no hay calle en esa dirección</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="832"/>
        <source>Outside the zone ν:</source>
        <translation>Fuera de la zona ν:</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="906"/>
        <source>frame export %1: no map</source>
        <translation>exportación del fotograma %1: no hay mapa</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="909"/>
        <source>frame export %1: the map has no size yet</source>
        <translation>exportación del fotograma %1: el mapa aún no tiene tamaño</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="912"/>
        <location filename="../app/studio/ReplayDock.cpp" line="937"/>
        <source>frame export %1: the file cannot be written (%2)</source>
        <translation>exportación del fotograma %1: no se puede escribir el archivo (%2)</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="918"/>
        <source>PatrolStudio replay</source>
        <translation>Reproducción de PatrolStudio</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="922"/>
        <source>frame export %1: the file cannot be written</source>
        <translation>exportación del fotograma %1: no se puede escribir el archivo</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="932"/>
        <source>frame export %1: the image cannot be written</source>
        <translation>exportación del fotograma %1: no se puede escribir la imagen</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="945"/>
        <source>frame export %1: no episode shown</source>
        <translation>exportación del fotograma %1: no se muestra ningún episodio</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="948"/>
        <source>frame export %1: use .png or .svg</source>
        <translation>exportación del fotograma %1: use .png o .svg</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="951"/>
        <location filename="../app/studio/ReplayDock.cpp" line="1052"/>
        <source>Exported %1</source>
        <translation>Exportado %1</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="958"/>
        <source>frames export %1: no episode shown</source>
        <translation>exportación de fotogramas %1: no se muestra ningún episodio</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="960"/>
        <source>frames export %1: an export is running</source>
        <translation>exportación de fotogramas %1: ya hay una exportación en curso</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="962"/>
        <source>frames export %1: no map</source>
        <translation>exportación de fotogramas %1: no hay mapa</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="964"/>
        <source>frames export %1: the folder cannot be created</source>
        <translation>exportación de fotogramas %1: no se puede crear la carpeta</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="334"/>
        <source>Writing frames… %1 %</source>
        <translation>Escribiendo fotogramas… %1 %</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="1013"/>
        <location filename="../app/studio/ReplayDock.cpp" line="1017"/>
        <source>frames export %1: the file cannot be written (%2)</source>
        <translation>exportación de fotogramas %1: no se puede escribir el archivo (%2)</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/studio/ReplayDock.cpp" line="976"/>
        <source>Exported %n frame(s) to %1</source>
        <translation>
            <numerusform>Exportado %n fotograma a %1</numerusform>
            <numerusform>Exportados %n fotogramas a %1</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="787"/>
        <source>Patrol %1 — node %2%3, reward %4</source>
        <translation>Patrulla %1 — nodo %2%3, recompensa %4</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="815"/>
        <source>&lt;b&gt;Patrol %1&lt;/b&gt; on node %2 (row %3, col %4), σ = %5, %6 visit(s)%7</source>
        <translation>&lt;b&gt;Patrulla %1&lt;/b&gt; en el nodo %2 (fila %3, col. %4), σ = %5, %6 visita(s)%7</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="1034"/>
        <source>route export %1: no episode shown</source>
        <translation>exportación de rutas %1: no se muestra ningún episodio</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="1058"/>
        <location filename="../app/studio/ReplayDock.cpp" line="1063"/>
        <source>Export frame</source>
        <translation>Exportar fotograma</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="1060"/>
        <source>PNG image (*.png);;SVG drawing (*.svg)</source>
        <translation>Imagen PNG (*.png);;Dibujo SVG (*.svg)</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="1068"/>
        <source>Export frames into</source>
        <translation>Exportar fotogramas en</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="1071"/>
        <location filename="../app/studio/ReplayDock.cpp" line="1073"/>
        <source>Export frames</source>
        <translation>Exportar fotogramas</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="1079"/>
        <location filename="../app/studio/ReplayDock.cpp" line="1083"/>
        <source>Export routes</source>
        <translation>Exportar rutas</translation>
    </message>
    <message>
        <location filename="../app/studio/ReplayDock.cpp" line="1080"/>
        <source>GeoJSON (*.geojson);;GPX (*.gpx);;GeoPackage (*.gpkg)</source>
        <translation>GeoJSON (*.geojson);;GPX (*.gpx);;GeoPackage (*.gpkg)</translation>
    </message>
</context>
<context>
    <name>patrol::studio::ReportRequestFactory</name>
    <message>
        <location filename="../app/studio/ReportRequestFactory.cpp" line="17"/>
        <source>Report: there is no grid with zone cells yet; build the grid first</source>
        <translation>Informe: aún no hay una cuadrícula con celdas de zona; construya primero la cuadrícula</translation>
    </message>
    <message>
        <location filename="../app/studio/ReportRequestFactory.cpp" line="20"/>
        <source>Untitled</source>
        <translation>Sin título</translation>
    </message>
    <message>
        <location filename="../app/studio/ReportRequestFactory.cpp" line="34"/>
        <source>Report: the run folder %1 has no readable config.json</source>
        <translation>Informe: la carpeta del entrenamiento %1 no tiene un config.json legible</translation>
    </message>
</context>
<context>
    <name>patrol::studio::ReportTask</name>
    <message>
        <location filename="../app/studio/ReportTask.cpp" line="12"/>
        <source>Report: canceled</source>
        <translation>Informe: cancelado</translation>
    </message>
    <message>
        <location filename="../app/studio/ReportTask.cpp" line="18"/>
        <source>Report: a report is being written; wait for it to finish</source>
        <translation>Informe: se está escribiendo un informe; espere a que termine</translation>
    </message>
</context>
<context>
    <name>patrol::studio::ReportWriter</name>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="257"/>
        <source>PatrolStudio %1 · %2 · %3</source>
        <translation>PatrolStudio %1 · %2 · %3</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="258"/>
        <source>Page %1 of %2</source>
        <translation>Página %1 de %2</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="266"/>
        <source>random</source>
        <translation>aleatorio</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="268"/>
        <source>best (highest-σ cells)</source>
        <translation>mejor (celdas de mayor σ)</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="270"/>
        <source>hybrid</source>
        <translation>híbrido</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="279"/>
        <location filename="../app/report/ReportWriter.cpp" line="366"/>
        <source>Zone</source>
        <translation>Zona</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="280"/>
        <source>Project</source>
        <translation>Proyecto</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="281"/>
        <source>Cell size s</source>
        <translation>Tamaño de celda s</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="281"/>
        <location filename="../app/report/ReportWriter.cpp" line="282"/>
        <location filename="../app/report/ReportWriter.cpp" line="317"/>
        <location filename="../app/report/ReportWriter.cpp" line="318"/>
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="282"/>
        <source>Snap distance D</source>
        <translation>Distancia de ajuste D</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="283"/>
        <source>Crimes counted</source>
        <translation>Delitos contados</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="284"/>
        <source>Patrols N</source>
        <translation>Patrullas N</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="285"/>
        <source>Line of sight L</source>
        <translation>Línea de visión L</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="286"/>
        <source>%1 (the greedy baseline of the episode sees L = 6)</source>
        <translation>%1 (la referencia voraz del episodio ve L = 6)</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="288"/>
        <source>Steps T</source>
        <translation>Pasos T</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="288"/>
        <source>%1 (%2 min each, shift %3–%4)</source>
        <translation>%1 (de %2 min cada uno, turno %3–%4)</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="292"/>
        <location filename="../app/report/ReportWriter.cpp" line="331"/>
        <location filename="../app/report/ReportWriter.cpp" line="421"/>
        <source>Start</source>
        <translation>Inicio</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="293"/>
        <source>ν (out of zone)</source>
        <translation>ν (fuera de la zona)</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="294"/>
        <source>η (normaliser)</source>
        <translation>η (normalizador)</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="295"/>
        <source>α (exploration)</source>
        <translation>α (exploración)</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="302"/>
        <source>Working CRS</source>
        <translation>SRC de trabajo</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="303"/>
        <source>Zone area</source>
        <translation>Área de la zona</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="303"/>
        <source>%1 km²</source>
        <translation>%1 km²</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="304"/>
        <source>Crime density</source>
        <translation>Densidad de delitos</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="304"/>
        <source>%1 per km²</source>
        <translation>%1 por km²</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="305"/>
        <source>Nodes (M)</source>
        <translation>Nodos (M)</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="306"/>
        <source>Zone nodes</source>
        <translation>Nodos de zona</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="307"/>
        <source>Auxiliary nodes</source>
        <translation>Nodos auxiliares</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="308"/>
        <source>Edges</source>
        <translation>Aristas</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="309"/>
        <source>Box (rows × cols)</source>
        <translation>Caja (filas × columnas)</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="309"/>
        <source>%1 × %2</source>
        <translation>%1 × %2</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="310"/>
        <source>Street features</source>
        <translation>Entidades de calles</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="311"/>
        <source>Crime points</source>
        <translation>Puntos de delito</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="312"/>
        <source>Crimes kept</source>
        <translation>Delitos conservados</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="313"/>
        <source>Crimes in zone nodes</source>
        <translation>Delitos en nodos de zona</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="314"/>
        <source>Dropped: too far</source>
        <translation>Descartados: demasiado lejos</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="315"/>
        <source>Dropped: outside cells</source>
        <translation>Descartados: fuera de las celdas</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="316"/>
        <source>Left out by the filter</source>
        <translation>Excluidos por el filtro</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="317"/>
        <source>Median snap distance</source>
        <translation>Mediana de la distancia de ajuste</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="318"/>
        <source>Maximum snap distance</source>
        <translation>Distancia de ajuste máxima</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="319"/>
        <source>Walkable cells (map)</source>
        <translation>Celdas transitables (mapa)</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="329"/>
        <source>Method</source>
        <translation>Método</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="330"/>
        <source>LoS</source>
        <translation>LdV</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="362"/>
        <source>Step</source>
        <translation>Paso</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="363"/>
        <source>Time</source>
        <translation>Hora</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="364"/>
        <source>Cell</source>
        <translation>Celda</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="365"/>
        <source>Row, col</source>
        <translation>Fila, col.</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="367"/>
        <source>Street</source>
        <translation>Calle</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="376"/>
        <source>yes</source>
        <translation>sí</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="376"/>
        <source>no</source>
        <translation>no</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="383"/>
        <source>%1 policy, episode %2. %3 steps from %4 to %5, %6 distinct cells; start at cell %7.</source>
        <translation>Política %1, episodio %2. %3 pasos de %4 a %5, %6 celdas distintas; inicio en la celda %7.</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="394"/>
        <source>Coverage index W_ψ: the share of the ψ % highest-σ zone cells visited during the shift; entropy: how unpredictable the routes are. Best value of each column in bold; the greedy baseline sits beside the learned policies. S: episodes evaluated.</source>
        <translation>Índice de cobertura W_ψ: la fracción del ψ % de celdas de la zona con mayor σ que se visitaron durante el turno; entropía: cuán impredecibles son las rutas. El mejor valor de cada columna, en negrita; la referencia voraz figura junto a las políticas aprendidas. S: episodios evaluados.</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="402"/>
        <source>Planner</source>
        <translation>Planificador</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="403"/>
        <source>Upper bound</source>
        <translation>Cota superior</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="407"/>
        <source>%1 L=%2</source>
        <translation>%1 L=%2</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="408"/>
        <source>%1: share of the bound</source>
        <translation>%1: fracción de la cota</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="413"/>
        <source>The upper bound is proven: no patrol routes of this length from the same starts can cover more of the highest-σ cells, so a share of 1.000 means a policy does as well as is possible.</source>
        <translation>La cota superior está demostrada: ninguna ruta de patrulla de esta longitud desde los mismos inicios puede cubrir más celdas de mayor σ, así que una fracción de 1.000 significa que una política lo hace tan bien como es posible.</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="421"/>
        <source>Row</source>
        <translation>Fila</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="421"/>
        <source>Counting</source>
        <translation>Conteo</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="438"/>
        <source>post-step</source>
        <translation>tras cada paso</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="438"/>
        <source>with starts</source>
        <translation>con los inicios</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="453"/>
        <source>Gap (1 − planner / bound)</source>
        <translation>Brecha (1 − planificador / cota)</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="463"/>
        <location filename="../app/report/ReportWriter.cpp" line="827"/>
        <source>How close to the best possible</source>
        <translation>Cuán cerca de lo mejor posible</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="492"/>
        <source>tile service</source>
        <translation>servicio de teselas</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="657"/>
        <source>Replay map: %1</source>
        <translation>Mapa de la reproducción: %1</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="657"/>
        <location filename="../app/report/ReportWriter.cpp" line="756"/>
        <location filename="../app/report/ReportWriter.cpp" line="1037"/>
        <source>Zone map: %1</source>
        <translation>Mapa de la zona: %1</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="707"/>
        <source>Coordinated patrol routes for one shift, made with PatrolStudio on %1. For the commander: the map, the coverage table and one route sheet per patrol; for the analyst: the data, the settings and the hashes to reproduce it.</source>
        <translation>Rutas de patrulla coordinadas para un turno, elaboradas con PatrolStudio el %1. Para el mando: el mapa, la tabla de cobertura y una hoja de ruta por patrulla; para el analista: los datos, la configuración y los hashes para reproducirlo.</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="712"/>
        <location filename="../app/report/ReportWriter.cpp" line="1022"/>
        <source>Scenario</source>
        <translation>Escenario</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="714"/>
        <location filename="../app/report/ReportWriter.cpp" line="1023"/>
        <source>Data sources</source>
        <translation>Fuentes de datos</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="492"/>
        <location filename="../app/report/ReportWriter.cpp" line="738"/>
        <location filename="../app/report/ReportWriter.cpp" line="744"/>
        <location filename="../app/report/ReportWriter.cpp" line="1135"/>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="493"/>
        <source> (layer %1)</source>
        <translation> (capa %1)</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="719"/>
        <location filename="../app/report/ReportWriter.cpp" line="1028"/>
        <source>No copyright or licence file beside the data.</source>
        <translation>No hay ningún archivo de derechos de autor ni de licencia junto a los datos.</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="722"/>
        <location filename="../app/report/ReportWriter.cpp" line="1033"/>
        <source>(from %1)</source>
        <translation>(de %1)</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="726"/>
        <location filename="../app/report/ReportWriter.cpp" line="1128"/>
        <source>Reproducibility</source>
        <translation>Reproducibilidad</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="728"/>
        <location filename="../app/report/ReportWriter.cpp" line="1131"/>
        <source>Product version</source>
        <translation>Versión del producto</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="728"/>
        <location filename="../app/report/ReportWriter.cpp" line="1131"/>
        <source>PatrolStudio %1 (Qt %2)</source>
        <translation>PatrolStudio %1 (Qt %2)</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="729"/>
        <location filename="../app/report/ReportWriter.cpp" line="1131"/>
        <source>Seed</source>
        <translation>Semilla</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="730"/>
        <location filename="../app/report/ReportWriter.cpp" line="1132"/>
        <source>Config hash</source>
        <translation>Hash de la configuración</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="750"/>
        <source>The config hash is the sha256 of the canonical config (compact JSON, keys sorted) saved beside the HTML version as config.json; the data hashes are the sha256 of the input files and of the cell table cells.jsonl.</source>
        <translation>El hash de la configuración es el sha256 de la configuración canónica (JSON compacto, claves ordenadas) guardada junto a la versión HTML como config.json; los hashes de los datos son los sha256 de los archivos de entrada y de la tabla de celdas cells.jsonl.</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="764"/>
        <source>σ heat map of the %1 m cells (viridis: dark low, yellow high), streets, crimes and the zone outline.</source>
        <translation>Mapa de calor de σ de las celdas de %1 m (viridis: oscuro bajo, amarillo alto), calles, delitos y el contorno de la zona.</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="765"/>
        <source>σ heat map of the %1 m cells (viridis: dark low, yellow high), streets and the zone outline.</source>
        <translation>Mapa de calor de σ de las celdas de %1 m (viridis: oscuro bajo, amarillo alto), calles y el contorno de la zona.</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="768"/>
        <location filename="../app/report/ReportWriter.cpp" line="1038"/>
        <source>Grid statistics</source>
        <translation>Estadísticas de la cuadrícula</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="784"/>
        <location filename="../app/report/ReportWriter.cpp" line="1041"/>
        <source>Training curves</source>
        <translation>Curvas de entrenamiento</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="827"/>
        <source>How close to the best possible (continued)</source>
        <translation>Cuán cerca de lo mejor posible (continuación)</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="868"/>
        <location filename="../app/report/ReportWriter.cpp" line="1075"/>
        <source>Audit</source>
        <translation>Auditoría</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/report/ReportWriter.cpp" line="881"/>
        <source>The shares of the %n area(s) are in the HTML version of this report.</source>
        <translation>
            <numerusform>Las partes de %n área están en la versión HTML de este informe.</numerusform>
            <numerusform>Las partes de las %n áreas están en la versión HTML de este informe.</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="886"/>
        <location filename="../app/report/ReportWriter.cpp" line="1087"/>
        <source>Lorenz curves of patrol time</source>
        <translation>Curvas de Lorenz del tiempo de patrulla</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="890"/>
        <location filename="../app/report/ReportWriter.cpp" line="1090"/>
        <source>Feedback loop: drift of the crime map (dashed: with the correction)</source>
        <translation>Bucle de retroalimentación: deriva del mapa del delito (discontinua: con la corrección)</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="896"/>
        <location filename="../app/report/ReportWriter.cpp" line="1093"/>
        <source>Trade-off: coverage against predictability</source>
        <translation>Compromiso: cobertura frente a previsibilidad</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="904"/>
        <location filename="../app/report/ReportWriter.cpp" line="1105"/>
        <source>Coverage W10 against positional predictability</source>
        <translation>Cobertura W10 frente a previsibilidad posicional</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="951"/>
        <location filename="../app/report/ReportWriter.cpp" line="960"/>
        <source>%1 run %2</source>
        <translation>Entrenamiento %1, %2</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="1233"/>
        <source>share of the cells, least patrolled first</source>
        <translation>parte de las celdas, las menos patrulladas primero</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="1234"/>
        <source>share of patrol time</source>
        <translation>parte del tiempo de patrulla</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="1237"/>
        <source>equal time on every cell</source>
        <translation>igual tiempo en cada celda</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="1239"/>
        <source>%1 (Gini %2)</source>
        <translation>%1 (Gini %2)</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="1254"/>
        <source>round</source>
        <translation>ronda</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="1255"/>
        <source>drift from the true crime map</source>
        <translation>deriva respecto al mapa real del delito</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="1268"/>
        <source>%1, corrected</source>
        <translation>%1, corregida</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="1279"/>
        <source>Positional predictability (1 = fully predictable)</source>
        <translation>Previsibilidad posicional (1 = del todo previsible)</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="1280"/>
        <source>Coverage W%1</source>
        <translation>Cobertura W%1</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="1307"/>
        <source>Randomised planner, target %1 %</source>
        <translation>Planificador aleatorizado, objetivo %1 %</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="1308"/>
        <source>Randomised planner, targets %1–%2 %</source>
        <translation>Planificador aleatorizado, objetivos %1–%2 %</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="787"/>
        <location filename="../app/report/ReportWriter.cpp" line="1042"/>
        <source>Episode reward (mean, min–max band)</source>
        <translation>Recompensa del episodio (media, banda mín.–máx.)</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="196"/>
        <source>Does the plan over-police a few streets, and can an observer predict it? One column per policy, over the zone&apos;s cells; docs/audit.md explains each number.</source>
        <translation>¿Sobrepatrulla el plan unas pocas calles, y puede un observador preverlo? Una columna por política, sobre las celdas de la zona; docs/audit.md explica cada cifra.</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="204"/>
        <source>Metric</source>
        <translation>Medida</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="213"/>
        <source>Coverage W (model-spec §6.2, over each policy&apos;s recorded shifts) against the audit&apos;s positional predictability: the mean over patrols and steps of the largest chance of finding the patrol on one cell (1: every shift alike, as a fixed plan). The randomised planner draws each shift from a mix of near-optimal plans; a lower coverage target buys a less predictable mix. Target: the share of the best possible coverage.</source>
        <translation>Cobertura W (model-spec §6.2, sobre los turnos registrados de cada política) frente a la previsibilidad posicional de la auditoría: la media, sobre patrullas y pasos, de la mayor probabilidad de encontrar la patrulla en una celda (1: todos los turnos iguales, como un plan fijo). El planificador aleatorizado sortea cada turno de una mezcla de planes casi óptimos; un objetivo de cobertura menor compra una mezcla menos previsible. Objetivo: la fracción de la mejor cobertura posible.</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="222"/>
        <source>Policy</source>
        <translation>Política</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="222"/>
        <source>Target</source>
        <translation>Objetivo</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="225"/>
        <source>Positional predictability</source>
        <translation>Previsibilidad posicional</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="235"/>
        <source>n/a</source>
        <translation>n/d</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="787"/>
        <location filename="../app/report/ReportWriter.cpp" line="1042"/>
        <source>Policy and value loss, entropy, KL</source>
        <translation>Pérdida de la política y del valor, entropía, KL</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="788"/>
        <location filename="../app/report/ReportWriter.cpp" line="1043"/>
        <source>Coverage W of the periodic evaluations (greedy dashed)</source>
        <translation>Cobertura W de las evaluaciones periódicas (voraz con trazo discontinuo)</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="802"/>
        <source>Coverage (continued)</source>
        <translation>Cobertura (continuación)</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="802"/>
        <location filename="../app/report/ReportWriter.cpp" line="1049"/>
        <source>Coverage</source>
        <translation>Cobertura</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="843"/>
        <location filename="../app/report/ReportWriter.cpp" line="1068"/>
        <source>Replay map: %1 policy, episode %2</source>
        <translation>Mapa de la reproducción: política %1, episodio %2</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="844"/>
        <source>The %1 patrols&apos; routes over the σ heat map, one colour each: a numbered dot at the start (%2), a ring on every cell visited, a square at the end (%3). Outlined: the highest-σ cells.</source>
        <translation>Las rutas de las %1 patrullas sobre el mapa de calor de σ, un color para cada una: un punto numerado al inicio (%2), un anillo en cada celda visitada, un cuadrado al final (%3). Resaltadas: las celdas de mayor σ.</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="861"/>
        <location filename="../app/report/ReportWriter.cpp" line="1071"/>
        <source>Patrol %1: %2 cells</source>
        <translation>Patrulla %1: %2 celdas</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="920"/>
        <location filename="../app/report/ReportWriter.cpp" line="1113"/>
        <source>Route sheet: Patrol %1</source>
        <translation>Hoja de ruta: patrulla %1</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="920"/>
        <source>Route sheet: Patrol %1 (continued)</source>
        <translation>Hoja de ruta: patrulla %1 (continuación)</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="954"/>
        <source>%1 run %2, canceled: %3 of its %4 environment steps</source>
        <translation>Entrenamiento %1, %2, cancelado: %3 de sus %4 pasos de entorno</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="955"/>
        <source>%1 run %2, partial (interrupted): %3 of its %4 environment steps</source>
        <translation>Entrenamiento %1, %2, parcial (interrumpido): %3 de sus %4 pasos de entorno</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="956"/>
        <source>%1 run %2, failed: %3 of its %4 environment steps</source>
        <translation>Entrenamiento %1, %2, fallido: %3 de sus %4 pasos de entorno</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="957"/>
        <source>%1 run %2, still training: %3 of its %4 environment steps</source>
        <translation>Entrenamiento %1, %2, aún entrenándose: %3 de sus %4 pasos de entorno</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="988"/>
        <source>%1 covers %2 % of the top 3 % crime cells per shift; the greedy baseline %3 %.</source>
        <translation>%1 cubre el %2 % del 3 % de celdas con más delitos en cada turno; la referencia voraz, el %3 %.</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="990"/>
        <source>%1 covers %2 % of the top 3 % crime cells per shift.</source>
        <translation>%1 cubre el %2 % del 3 % de celdas con más delitos en cada turno.</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="992"/>
        <source>The greedy baseline covers %1 % of the top 3 % crime cells per shift.</source>
        <translation>La referencia voraz cubre el %1 % del 3 % de celdas con más delitos en cada turno.</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="1015"/>
        <source>Made with PatrolStudio %1 on %2.</source>
        <translation>Elaborado con PatrolStudio %1 el %2.</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="1037"/>
        <source>Zone map with the σ heat map</source>
        <translation>Mapa de la zona con el mapa de calor de σ</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="1068"/>
        <source>The patrols&apos; routes over the heat map</source>
        <translation>Las rutas de las patrullas sobre el mapa de calor</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="1137"/>
        <source>The config hash is the sha256 of this canonical config (compact JSON, keys sorted), also saved as %1/config.json.</source>
        <translation>El hash de la configuración es el sha256 de esta configuración canónica (JSON compacto, claves ordenadas), guardada también como %1/config.json.</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="1190"/>
        <location filename="../app/report/ReportWriter.cpp" line="1197"/>
        <location filename="../app/report/ReportWriter.cpp" line="1207"/>
        <source>env steps</source>
        <translation>pasos de entorno</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="1191"/>
        <source>episode reward</source>
        <translation>recompensa del episodio</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="1193"/>
        <source>mean</source>
        <translation>media</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="1198"/>
        <source>loss, entropy, KL</source>
        <translation>pérdida, entropía, KL</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="1200"/>
        <source>policy loss</source>
        <translation>pérdida de la política</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="1199"/>
        <location filename="../app/report/ReportWriter.cpp" line="1201"/>
        <source>value loss</source>
        <translation>pérdida del valor</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="1192"/>
        <source>min–max</source>
        <translation>mín.–máx.</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="1202"/>
        <source>entropy</source>
        <translation>entropía</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="1203"/>
        <source>KL</source>
        <translation>KL</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="1208"/>
        <source>coverage W</source>
        <translation>cobertura W</translation>
    </message>
    <message>
        <location filename="../app/report/ReportWriter.cpp" line="1215"/>
        <source>%1 greedy</source>
        <translation>%1 voraz</translation>
    </message>
</context>
<context>
    <name>patrol::studio::RoadTypesDialog</name>
    <message>
        <location filename="../app/studio/RoadTypesDialog.cpp" line="15"/>
        <source>Road Types</source>
        <translation>Tipos de vía</translation>
    </message>
    <message>
        <location filename="../app/studio/RoadTypesDialog.cpp" line="17"/>
        <source>OpenStreetMap maps footways, steps and tram platforms as lines like any street. Uncheck the kinds your patrols cannot use; the grid is built again without them.</source>
        <translation>OpenStreetMap dibuja las aceras, las escaleras y los andenes de tranvía como líneas, igual que cualquier calle. Desmarque los tipos que sus patrullas no pueden usar; la malla se vuelve a construir sin ellos.</translation>
    </message>
    <message>
        <location filename="../app/studio/RoadTypesDialog.cpp" line="38"/>
        <source>Footways (footway, path, pedestrian)</source>
        <translation>Aceras y sendas (footway, path, pedestrian)</translation>
    </message>
    <message>
        <location filename="../app/studio/RoadTypesDialog.cpp" line="39"/>
        <source>Platforms (platform)</source>
        <translation>Andenes (platform)</translation>
    </message>
    <message>
        <location filename="../app/studio/RoadTypesDialog.cpp" line="40"/>
        <source>Steps (steps)</source>
        <translation>Escaleras (steps)</translation>
    </message>
    <message>
        <location filename="../app/studio/RoadTypesDialog.cpp" line="41"/>
        <source>Cycleways (cycleway)</source>
        <translation>Carriles bici (cycleway)</translation>
    </message>
    <message>
        <location filename="../app/studio/RoadTypesDialog.cpp" line="42"/>
        <source>Service roads (service)</source>
        <translation>Vías de servicio (service)</translation>
    </message>
</context>
<context>
    <name>patrol::studio::RunController</name>
    <message>
        <location filename="../app/studio/RunController.cpp" line="52"/>
        <source>Train: build a grid first</source>
        <translation>Entrenar: construya primero una cuadrícula</translation>
    </message>
    <message>
        <location filename="../app/studio/RunController.cpp" line="96"/>
        <source>Plan Sweep: build a grid first</source>
        <translation>Planificar barrido: construya primero una cuadrícula</translation>
    </message>
    <message>
        <location filename="../app/studio/RunController.cpp" line="102"/>
        <source>Plan Sweep: %1 holds other files and no sweep.json; choose an empty or new folder</source>
        <translation>Planificar barrido: %1 contiene otros archivos y ningún sweep.json; elija una carpeta vacía o nueva</translation>
    </message>
    <message>
        <location filename="../app/studio/RunController.cpp" line="112"/>
        <source>Plan Sweep: %1</source>
        <translation>Planificar barrido: %1</translation>
    </message>
    <message>
        <location filename="../app/studio/RunController.cpp" line="122"/>
        <source>%1: a run is training; cancel it or wait for it to finish</source>
        <translation>%1: hay un entrenamiento en curso; cancélelo o espere a que termine</translation>
    </message>
    <message>
        <location filename="../app/studio/RunController.cpp" line="135"/>
        <source>Resume</source>
        <translation>Reanudar</translation>
    </message>
    <message>
        <location filename="../app/studio/RunController.cpp" line="140"/>
        <source>Resume %1: only a canceled or interrupted run with a checkpoint can be resumed (this one is %2)</source>
        <translation>Reanudar %1: solo se puede reanudar un entrenamiento cancelado o interrumpido con punto de control (estado de este: %2)</translation>
    </message>
    <message>
        <location filename="../app/studio/RunController.cpp" line="165"/>
        <source>Reopen</source>
        <translation>Reabrir</translation>
    </message>
</context>
<context>
    <name>patrol::studio::RunListModel</name>
    <message>
        <location filename="../app/studio/RunListModel.cpp" line="30"/>
        <source>running</source>
        <translation>en curso</translation>
    </message>
    <message>
        <location filename="../app/studio/RunListModel.cpp" line="32"/>
        <source>finished</source>
        <translation>terminado</translation>
    </message>
    <message>
        <location filename="../app/studio/RunListModel.cpp" line="34"/>
        <source>canceled</source>
        <translation>cancelado</translation>
    </message>
    <message>
        <location filename="../app/studio/RunListModel.cpp" line="36"/>
        <source>interrupted</source>
        <translation>interrumpido</translation>
    </message>
    <message>
        <location filename="../app/studio/RunListModel.cpp" line="38"/>
        <source>failed</source>
        <translation>fallido</translation>
    </message>
    <message>
        <location filename="../app/studio/RunListModel.cpp" line="47"/>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <location filename="../app/studio/RunListModel.cpp" line="49"/>
        <source>%1 min %2 s</source>
        <translation>%1 min %2 s</translation>
    </message>
    <message>
        <location filename="../app/studio/RunListModel.cpp" line="50"/>
        <source>%1 h %2 min</source>
        <translation>%1 h %2 min</translation>
    </message>
    <message>
        <location filename="../app/studio/RunListModel.cpp" line="59"/>
        <source>Run</source>
        <translation>Entrenamiento</translation>
    </message>
    <message>
        <location filename="../app/studio/RunListModel.cpp" line="61"/>
        <source>Zone</source>
        <translation>Zona</translation>
    </message>
    <message>
        <location filename="../app/studio/RunListModel.cpp" line="63"/>
        <source>Algorithm</source>
        <translation>Algoritmo</translation>
    </message>
    <message>
        <location filename="../app/studio/RunListModel.cpp" line="65"/>
        <source>Preset</source>
        <translation>Preajuste</translation>
    </message>
    <message>
        <location filename="../app/studio/RunListModel.cpp" line="67"/>
        <source>N</source>
        <translation>N</translation>
    </message>
    <message>
        <location filename="../app/studio/RunListModel.cpp" line="69"/>
        <source>L</source>
        <translation>L</translation>
    </message>
    <message>
        <location filename="../app/studio/RunListModel.cpp" line="71"/>
        <source>Start</source>
        <translation>Inicio</translation>
    </message>
    <message>
        <location filename="../app/studio/RunListModel.cpp" line="73"/>
        <source>Seed</source>
        <translation>Semilla</translation>
    </message>
    <message>
        <location filename="../app/studio/RunListModel.cpp" line="75"/>
        <source>Status</source>
        <translation>Estado</translation>
    </message>
    <message>
        <location filename="../app/studio/RunListModel.cpp" line="77"/>
        <source>Env steps</source>
        <translation>Pasos de entorno</translation>
    </message>
    <message>
        <location filename="../app/studio/RunListModel.cpp" line="79"/>
        <source>Best W3</source>
        <translation>Mejor W3</translation>
    </message>
    <message>
        <location filename="../app/studio/RunListModel.cpp" line="81"/>
        <source>Duration</source>
        <translation>Duración</translation>
    </message>
    <message>
        <location filename="../app/studio/RunListModel.cpp" line="100"/>
        <source>starting</source>
        <translation>iniciando</translation>
    </message>
    <message>
        <location filename="../app/studio/RunListModel.cpp" line="102"/>
        <source>unreadable</source>
        <translation>ilegible</translation>
    </message>
    <message>
        <location filename="../app/studio/RunListModel.cpp" line="112"/>
        <source>greedy W3 %1</source>
        <translation>W3 voraz %1</translation>
    </message>
    <message>
        <location filename="../app/studio/RunListModel.cpp" line="144"/>
        <source>%1 of %2</source>
        <translation>%1 de %2</translation>
    </message>
    <message>
        <location filename="../app/studio/RunListModel.cpp" line="147"/>
        <source>n/a</source>
        <translation>n/d</translation>
    </message>
</context>
<context>
    <name>patrol::studio::RunsDock</name>
    <message>
        <location filename="../app/studio/RunsDock.cpp" line="31"/>
        <location filename="../app/studio/RunsDock.cpp" line="64"/>
        <source>Runs</source>
        <translation>Entrenamientos</translation>
    </message>
    <message>
        <location filename="../app/studio/RunsDock.cpp" line="50"/>
        <source>Re&amp;open</source>
        <translation>Re&amp;abrir</translation>
    </message>
    <message>
        <location filename="../app/studio/RunsDock.cpp" line="51"/>
        <source>Show the run&apos;s curves and settings in the Training panel</source>
        <translation>Mostrar las curvas y la configuración del entrenamiento en el panel Entrenamiento</translation>
    </message>
    <message>
        <location filename="../app/studio/RunsDock.cpp" line="52"/>
        <source>Res&amp;ume</source>
        <translation>&amp;Reanudar</translation>
    </message>
    <message>
        <location filename="../app/studio/RunsDock.cpp" line="53"/>
        <source>Continue a canceled or interrupted run from its checkpoint, in its folder</source>
        <translation>Continuar un entrenamiento cancelado o interrumpido desde su punto de control, en su carpeta</translation>
    </message>
    <message>
        <location filename="../app/studio/RunsDock.cpp" line="54"/>
        <source>D&amp;uplicate…</source>
        <translation>&amp;Duplicar…</translation>
    </message>
    <message>
        <location filename="../app/studio/RunsDock.cpp" line="55"/>
        <source>Copy the run&apos;s settings into the Training panel; change them and Start a new run</source>
        <translation>Copiar la configuración del entrenamiento en el panel Entrenamiento; modifíquela y pulse Iniciar para un entrenamiento nuevo</translation>
    </message>
    <message>
        <location filename="../app/studio/RunsDock.cpp" line="56"/>
        <source>&amp;Delete…</source>
        <translation>&amp;Borrar…</translation>
    </message>
    <message>
        <location filename="../app/studio/RunsDock.cpp" line="57"/>
        <source>Delete the run&apos;s folder and remove it from the project</source>
        <translation>Borrar la carpeta del entrenamiento y quitarlo del proyecto</translation>
    </message>
    <message>
        <location filename="../app/studio/RunsDock.cpp" line="65"/>
        <source>Sweeps</source>
        <translation>Barridos</translation>
    </message>
    <message>
        <location filename="../app/studio/RunsDock.cpp" line="123"/>
        <source>&amp;Open Sweep…</source>
        <translation>&amp;Abrir barrido…</translation>
    </message>
    <message>
        <location filename="../app/studio/RunsDock.cpp" line="124"/>
        <source>Add a sweep folder (patrol sweep plan, or Plan Sweep in the Training panel) to the project</source>
        <translation>Añadir al proyecto una carpeta de barrido (patrol sweep plan, o Planificar barrido en el panel Entrenamiento)</translation>
    </message>
    <message>
        <location filename="../app/studio/RunsDock.cpp" line="125"/>
        <source>&amp;Show…</source>
        <translation>&amp;Mostrar…</translation>
    </message>
    <message>
        <location filename="../app/studio/RunsDock.cpp" line="126"/>
        <source>The sweep&apos;s table over the seeds, its curves, Run Here and Merge</source>
        <translation>La tabla del barrido sobre las semillas, sus curvas, Ejecutar aquí y Combinar</translation>
    </message>
    <message>
        <location filename="../app/studio/RunsDock.cpp" line="127"/>
        <source>Re&amp;open Run</source>
        <translation>Re&amp;abrir entrenamiento</translation>
    </message>
    <message>
        <location filename="../app/studio/RunsDock.cpp" line="128"/>
        <source>Show the selected run&apos;s curves and settings in the Training panel</source>
        <translation>Mostrar las curvas y la configuración del entrenamiento seleccionado en el panel Entrenamiento</translation>
    </message>
    <message>
        <location filename="../app/studio/RunsDock.cpp" line="129"/>
        <source>&amp;Remove</source>
        <translation>&amp;Quitar</translation>
    </message>
    <message>
        <location filename="../app/studio/RunsDock.cpp" line="130"/>
        <source>Remove the sweep from the project; its folder and runs stay</source>
        <translation>Quitar el barrido del proyecto; su carpeta y sus entrenamientos se conservan</translation>
    </message>
    <message>
        <location filename="../app/studio/RunsDock.cpp" line="153"/>
        <source>Open Sweep</source>
        <translation>Abrir barrido</translation>
    </message>
    <message>
        <location filename="../app/studio/RunsDock.cpp" line="216"/>
        <source>Open Sweep: %1</source>
        <translation>Abrir barrido: %1</translation>
    </message>
    <message>
        <location filename="../app/studio/RunsDock.cpp" line="263"/>
        <source>Remove %1: the sweep is training or merging in its window; cancel it first</source>
        <translation>Quitar %1: el barrido está entrenando o combinando en su ventana; cancélelo primero</translation>
    </message>
    <message>
        <location filename="../app/studio/RunsDock.cpp" line="287"/>
        <source>No sweeps yet: Plan Sweep in the Training panel, or Open Sweep for a folder of patrol sweep plan.</source>
        <translation>Aún no hay barridos: Planificar barrido en el panel Entrenamiento, o Abrir barrido para una carpeta de patrol sweep plan.</translation>
    </message>
    <message>
        <location filename="../app/studio/RunsDock.cpp" line="289"/>
        <source>Select a sweep or one of its runs.</source>
        <translation>Seleccione un barrido o uno de sus entrenamientos.</translation>
    </message>
    <message>
        <location filename="../app/studio/RunsDock.cpp" line="342"/>
        <source>No runs yet: train one in the Training panel.</source>
        <translation>Aún no hay entrenamientos: entrene uno en el panel Entrenamiento.</translation>
    </message>
    <message>
        <location filename="../app/studio/RunsDock.cpp" line="342"/>
        <source>Select a run.</source>
        <translation>Seleccione un entrenamiento.</translation>
    </message>
    <message>
        <location filename="../app/studio/RunsDock.cpp" line="368"/>
        <source>Duplicate: the run cannot be read</source>
        <translation>Duplicar: no se puede leer el entrenamiento</translation>
    </message>
    <message>
        <location filename="../app/studio/RunsDock.cpp" line="372"/>
        <source>The settings of %1 are in the Training panel: change them, then Start a new run.</source>
        <translation>La configuración de %1 está en el panel Entrenamiento: modifíquela y pulse Iniciar para un entrenamiento nuevo.</translation>
    </message>
    <message>
        <location filename="../app/studio/RunsDock.cpp" line="383"/>
        <source>Delete %1: the run is training; cancel it first</source>
        <translation>Borrar %1: el entrenamiento está en curso; cancélelo primero</translation>
    </message>
    <message>
        <location filename="../app/studio/RunsDock.cpp" line="390"/>
        <source>Delete %1: not a run folder (no config.json or cells.jsonl); left as it is</source>
        <translation>Borrar %1: no es una carpeta de entrenamiento (no hay config.json ni cells.jsonl); se deja como está</translation>
    </message>
    <message>
        <location filename="../app/studio/RunsDock.cpp" line="394"/>
        <source>Delete Run</source>
        <translation>Borrar entrenamiento</translation>
    </message>
    <message>
        <location filename="../app/studio/RunsDock.cpp" line="395"/>
        <source>Delete the run %1 and its folder?
%2
Its checkpoint and metrics cannot be recovered.</source>
        <translation>¿Borrar el entrenamiento %1 y su carpeta?
%2
Su punto de control y sus métricas no se podrán recuperar.</translation>
    </message>
    <message>
        <location filename="../app/studio/RunsDock.cpp" line="401"/>
        <source>Delete %1: the folder could not be removed entirely</source>
        <translation>Borrar %1: no se pudo eliminar la carpeta por completo</translation>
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
        <location filename="../app/studio/StatisticsDock.cpp" line="52"/>
        <source>Working CRS</source>
        <translation>SRC de trabajo</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="53"/>
        <source>%1 km²</source>
        <translation>%1 km²</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="53"/>
        <source>Zone area</source>
        <translation>Área de la zona</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="54"/>
        <source>Crime density</source>
        <translation>Densidad de delitos</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="54"/>
        <source>%1 per km²</source>
        <translation>%1 por km²</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="55"/>
        <source>Nodes (M)</source>
        <translation>Nodos (M)</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="56"/>
        <source>Edges</source>
        <translation>Aristas</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="57"/>
        <source>Zone nodes</source>
        <translation>Nodos de zona</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="58"/>
        <source>Auxiliary nodes</source>
        <translation>Nodos auxiliares</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="59"/>
        <source>Walkable cells (map)</source>
        <translation>Celdas transitables (mapa)</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="60"/>
        <source>Box (rows × cols)</source>
        <translation>Caja (filas × columnas)</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="60"/>
        <source>%1 × %2</source>
        <translation>%1 × %2</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="61"/>
        <source>Crime points</source>
        <translation>Puntos de delito</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="62"/>
        <source>Crimes kept</source>
        <translation>Delitos conservados</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="63"/>
        <source>Crimes in zone nodes</source>
        <translation>Delitos en nodos de zona</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="64"/>
        <source>Dropped: too far from a street</source>
        <translation>Descartados: demasiado lejos de una calle</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="65"/>
        <source>Dropped: outside the kept cells</source>
        <translation>Descartados: fuera de las celdas conservadas</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="66"/>
        <source>Left out by the crime filter</source>
        <translation>Excluidos por el filtro de delitos</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="67"/>
        <source>Median snap distance</source>
        <translation>Mediana de la distancia de ajuste</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="67"/>
        <location filename="../app/studio/StatisticsDock.cpp" line="68"/>
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="68"/>
        <source>Maximum snap distance</source>
        <translation>Distancia de ajuste máxima</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="71"/>
        <source>Road types left out</source>
        <translation>Tipos de vía excluidos</translation>
    </message>
    <message>
        <location filename="../app/studio/StatisticsDock.cpp" line="71"/>
        <source>%1 (%2 streets)</source>
        <translation>%1 (%2 calles)</translation>
    </message>
</context>
<context>
    <name>patrol::studio::StudioActions</name>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="60"/>
        <source>&amp;File</source>
        <translation>&amp;Archivo</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="61"/>
        <source>&amp;New Project</source>
        <translation>&amp;Nuevo proyecto</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="62"/>
        <source>Start an empty project: then open streets and crimes, draw a zone and build the grid</source>
        <translation>Empezar un proyecto vacío: después abra calles y delitos, dibuje una zona y construya la cuadrícula</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="64"/>
        <source>New S&amp;ynthetic City…</source>
        <translation>Nueva ciudad sin&amp;tética…</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="65"/>
        <source>Generate a seeded street grid with hotspot crimes (for a class, no data files needed) and build its grid</source>
        <translation>Generar una red de calles con semilla y delitos concentrados en focos (para una clase, sin archivos de datos) y construir su cuadrícula</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="67"/>
        <source>&amp;Open Project…</source>
        <translation>&amp;Abrir proyecto…</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="69"/>
        <source>Open Project</source>
        <translation>Abrir proyecto</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="70"/>
        <location filename="../app/studio/StudioActions.cpp" line="80"/>
        <location filename="../app/studio/StudioActions.cpp" line="90"/>
        <source>PatrolStudio projects (*.patrolproj)</source>
        <translation>Proyectos de PatrolStudio (*.patrolproj)</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="75"/>
        <source>&amp;Save Project</source>
        <translation>&amp;Guardar proyecto</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="79"/>
        <source>Save Project</source>
        <translation>Guardar proyecto</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="79"/>
        <location filename="../app/studio/StudioActions.cpp" line="89"/>
        <source>project.patrolproj</source>
        <translation>proyecto.patrolproj</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="85"/>
        <source>Save Project &amp;As…</source>
        <translation>Guardar proyecto &amp;como…</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="88"/>
        <source>Save Project As</source>
        <translation>Guardar proyecto como</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="95"/>
        <source>&amp;Export Map…</source>
        <translation>&amp;Exportar mapa…</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="95"/>
        <source>Ctrl+E</source>
        <translation>Ctrl+E</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="97"/>
        <source>Export Map</source>
        <translation>Exportar mapa</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="97"/>
        <source>map.png</source>
        <translation>mapa.png</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="98"/>
        <source>PNG image (*.png);;SVG drawing (*.svg)</source>
        <translation>Imagen PNG (*.png);;Dibujo SVG (*.svg)</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="103"/>
        <source>&amp;Report…</source>
        <translation>&amp;Informe…</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="103"/>
        <source>Ctrl+Shift+P</source>
        <translation>Ctrl+Shift+P</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="104"/>
        <source>Write the report for a commander or a class: a PDF and an HTML version beside it</source>
        <translation>Escribir el informe para un mando o una clase: un PDF y, junto a él, una versión HTML</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="106"/>
        <source>Report</source>
        <translation>Informe</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="106"/>
        <source>report.pdf</source>
        <translation>informe.pdf</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="107"/>
        <source>PDF and HTML report (*.pdf)</source>
        <translation>Informe PDF y HTML (*.pdf)</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="112"/>
        <source>&amp;Quit</source>
        <translation>&amp;Salir</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="114"/>
        <source>Open S&amp;treets…</source>
        <translation>Abrir &amp;calles…</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="114"/>
        <source>Ctrl+Alt+S</source>
        <translation>Ctrl+Alt+S</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="116"/>
        <source>Open &amp;Crimes…</source>
        <translation>Abrir &amp;delitos…</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="116"/>
        <source>Ctrl+Alt+C</source>
        <translation>Ctrl+Alt+C</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="118"/>
        <source>Road &amp;Types…</source>
        <translation>&amp;Tipos de vía…</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="119"/>
        <source>Which kinds of OpenStreetMap way count as streets (footways, steps, platforms, cycleways, service roads)</source>
        <translation>Qué tipos de vía de OpenStreetMap cuentan como calles (aceras, escaleras, andenes, carriles bici, vías de servicio)</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="121"/>
        <source>Open &amp;Recent</source>
        <translation>Abrir &amp;reciente</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="137"/>
        <source>&amp;Edit</source>
        <translation>&amp;Editar</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="138"/>
        <source>&amp;Undo</source>
        <translation>&amp;Deshacer</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="142"/>
        <source>&amp;Redo</source>
        <translation>&amp;Rehacer</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="144"/>
        <source>Ctrl+Shift+Z</source>
        <translation>Ctrl+Shift+Z</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="148"/>
        <source>&amp;Preferences…</source>
        <translation>&amp;Preferencias…</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="156"/>
        <source>&amp;View</source>
        <translation>&amp;Ver</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="157"/>
        <source>Zoom &amp;In</source>
        <translation>&amp;Acercar</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="159"/>
        <source>Zoom &amp;Out</source>
        <translation>A&amp;lejar</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="161"/>
        <source>Zoom to &amp;Extent</source>
        <translation>Ver &amp;todo</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="161"/>
        <source>Ctrl+Shift+F</source>
        <translation>Ctrl+Shift+F</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="164"/>
        <source>Zoom to &amp;Zone</source>
        <translation>Ver la &amp;zona</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="164"/>
        <source>Ctrl+Shift+J</source>
        <translation>Ctrl+Shift+J</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="166"/>
        <source>Zoom to &amp;Grid</source>
        <translation>Ver la &amp;cuadrícula</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="166"/>
        <source>Ctrl+Shift+G</source>
        <translation>Ctrl+Shift+G</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="170"/>
        <source>&amp;Pan</source>
        <translation>&amp;Desplazar</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="170"/>
        <source>P</source>
        <translation>P</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="176"/>
        <source>&amp;Panels</source>
        <translation>&amp;Paneles</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="185"/>
        <source>&amp;Zone</source>
        <translation>&amp;Zona</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="186"/>
        <source>&amp;Draw Zone</source>
        <translation>&amp;Dibujar zona</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="186"/>
        <source>Ctrl+D</source>
        <translation>Ctrl+D</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="187"/>
        <source>Click the vertices; double-click or Enter to finish, Esc to cancel, Backspace to remove the last vertex</source>
        <translation>Haga clic en los vértices; doble clic o Intro para terminar, Esc para cancelar, Retroceso para quitar el último vértice</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="190"/>
        <source>&amp;Edit Vertices</source>
        <translation>&amp;Editar vértices</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="190"/>
        <source>Ctrl+Shift+E</source>
        <translation>Ctrl+Shift+E</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="191"/>
        <source>Drag a vertex of the selected zone to move it; double-click an edge to insert one</source>
        <translation>Arrastre un vértice de la zona seleccionada para moverlo; doble clic en un lado para insertar uno</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="194"/>
        <source>&amp;Select Zone</source>
        <translation>&amp;Seleccionar zona</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="194"/>
        <source>S</source>
        <translation>S</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="195"/>
        <source>Click a zone to select it (the zone the grid is built for); Delete removes it; drag to pan</source>
        <translation>Haga clic en una zona para seleccionarla (la zona para la que se construye la cuadrícula); Supr la elimina; arrastre para desplazar</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="201"/>
        <source>&amp;Rename Zone…</source>
        <translation>&amp;Renombrar zona…</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="201"/>
        <source>F2</source>
        <translation>F2</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="207"/>
        <source>Rename Zone</source>
        <translation>Renombrar zona</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="207"/>
        <source>Name:</source>
        <translation>Nombre:</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="212"/>
        <source>De&amp;lete Zone</source>
        <translation>&amp;Borrar zona</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="212"/>
        <source>Ctrl+Del</source>
        <translation>Ctrl+Del</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="214"/>
        <source>&amp;Import Zones…</source>
        <translation>&amp;Importar zonas…</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="214"/>
        <source>Ctrl+Shift+I</source>
        <translation>Ctrl+Shift+I</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="215"/>
        <source>Add zones from a polygon layer (police beats, districts), named by an attribute</source>
        <translation>Añadir zonas desde una capa de polígonos (sectores policiales, distritos), con el nombre de un atributo</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="225"/>
        <source>&amp;Grid</source>
        <translation>&amp;Cuadrícula</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="226"/>
        <source>&amp;Build Grid</source>
        <translation>&amp;Construir cuadrícula</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="226"/>
        <source>Ctrl+B</source>
        <translation>Ctrl+B</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="228"/>
        <source>&amp;Cancel Build</source>
        <translation>Ca&amp;ncelar construcción</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="228"/>
        <source>Ctrl+.</source>
        <translation>Ctrl+.</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="231"/>
        <source>E&amp;xport Grid…</source>
        <translation>E&amp;xportar cuadrícula…</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="231"/>
        <source>Ctrl+Shift+X</source>
        <translation>Ctrl+Shift+X</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="233"/>
        <source>Export Grid</source>
        <translation>Exportar cuadrícula</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="233"/>
        <source>grid.gpkg</source>
        <translation>malla.gpkg</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="234"/>
        <source>GeoPackage (*.gpkg);;Cell table (*.jsonl);;Statistics CSV (*.csv);;Statistics JSON (*.json)</source>
        <translation>GeoPackage (*.gpkg);;Tabla de celdas (*.jsonl);;Estadísticas CSV (*.csv);;Estadísticas JSON (*.json)</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="247"/>
        <source>&amp;Help</source>
        <translation>A&amp;yuda</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="248"/>
        <source>&amp;About PatrolStudio</source>
        <translation>&amp;Acerca de PatrolStudio</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="250"/>
        <source>About PatrolStudio</source>
        <translation>Acerca de PatrolStudio</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="251"/>
        <source>&lt;b&gt;PatrolStudio %1&lt;/b&gt;&lt;p&gt;Plans police patrol routes with cooperative multi-agent reinforcement learning (after Palma-Borda et al., “Cooperative Patrol Routing”).&lt;/p&gt;</source>
        <translation>&lt;b&gt;PatrolStudio %1&lt;/b&gt;&lt;p&gt;Planifica rutas de patrulla policial con aprendizaje por refuerzo multiagente cooperativo (según Palma-Borda et al., «Cooperative Patrol Routing»).&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="255"/>
        <source>&amp;User Guide</source>
        <translation>&amp;Guía del usuario</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="267"/>
        <source>&amp;Teaching Mode</source>
        <translation>&amp;Modo de enseñanza</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="276"/>
        <source>Main</source>
        <translation>Principal</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioActions.cpp" line="293"/>
        <source>&amp;%1 %2</source>
        <translation>&amp;%1 %2</translation>
    </message>
</context>
<context>
    <name>patrol::studio::StudioSession</name>
    <message>
        <location filename="../app/studio/StudioSession.cpp" line="162"/>
        <source>New project: open streets and crimes (File menu), draw a zone, then build the grid</source>
        <translation>Proyecto nuevo: abra calles y delitos (menú Archivo), dibuje una zona y construya la cuadrícula</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioSession.cpp" line="189"/>
        <source>Zone %1</source>
        <translation>Zona %1</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioSession.cpp" line="267"/>
        <source>Saved %1</source>
        <translation>Guardado %1</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioSession.cpp" line="280"/>
        <source>New synthetic city: the name “%1” cannot be a file name</source>
        <translation>Nueva ciudad sintética: el nombre «%1» no puede ser un nombre de archivo</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioSession.cpp" line="284"/>
        <source>New synthetic city: the folder %1 cannot be created</source>
        <translation>Nueva ciudad sintética: no se puede crear la carpeta %1</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioSession.cpp" line="289"/>
        <source>Generating the synthetic city…</source>
        <translation>Generando la ciudad sintética…</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioSession.cpp" line="317"/>
        <source>Export grid: there is no grid yet; build one first</source>
        <translation>Exportar cuadrícula: aún no hay cuadrícula; construya una primero</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioSession.cpp" line="322"/>
        <source>Export grid %1: the file name must end in .gpkg, .jsonl, .csv or .json</source>
        <translation>Exportar cuadrícula %1: el nombre del archivo debe terminar en .gpkg, .jsonl, .csv o .json</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioSession.cpp" line="332"/>
        <source>Exported %1</source>
        <translation>Exportado %1</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioSession.cpp" line="355"/>
        <source>Autosave failed: %1</source>
        <translation>Falló el autoguardado: %1</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioSession.cpp" line="390"/>
        <source>The %1 file %2 is missing</source>
        <translation>Falta el archivo de %1 %2</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioSession.cpp" line="399"/>
        <source>streets</source>
        <translation>calles</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioSession.cpp" line="400"/>
        <source>crimes</source>
        <translation>delitos</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioSession.cpp" line="403"/>
        <source>zone %1</source>
        <translation>zona %1</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioSession.cpp" line="538"/>
        <source>Build grid: the project has no zone; draw or import one first</source>
        <translation>Construir cuadrícula: el proyecto no tiene ninguna zona; dibuje o importe una primero</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioSession.cpp" line="541"/>
        <source>Building the grid…</source>
        <translation>Construyendo la cuadrícula…</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioSession.cpp" line="556"/>
        <source>Reading the streets and crimes…</source>
        <translation>Leyendo las calles y los delitos…</translation>
    </message>
</context>
<context>
    <name>patrol::studio::StudioStatusBar</name>
    <message>
        <location filename="../app/studio/StudioStatusBar.cpp" line="59"/>
        <source>Grid build canceled</source>
        <translation>Construcción de la cuadrícula cancelada</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/studio/StudioStatusBar.cpp" line="71"/>
        <source>%n street(s), %1 crimes — draw a zone (Ctrl+D), then build the grid (Ctrl+B)</source>
        <translation>
            <numerusform>%n calle, %1 delitos — dibuje una zona (Ctrl+D) y construya la cuadrícula (Ctrl+B)</numerusform>
            <numerusform>%n calles, %1 delitos — dibuje una zona (Ctrl+D) y construya la cuadrícula (Ctrl+B)</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/studio/StudioStatusBar.cpp" line="87"/>
        <source>M %1 · zone nodes %2 · aux %3 · edges %4 · %5 km² · crimes kept %6, dropped %7</source>
        <translation>M %1 · nodos de zona %2 · aux %3 · aristas %4 · %5 km² · delitos conservados %6, descartados %7</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioStatusBar.cpp" line="104"/>
        <source>E %1  N %2 m</source>
        <translation>E %1  N %2 m</translation>
    </message>
    <message>
        <location filename="../app/studio/StudioStatusBar.cpp" line="120"/>
        <source>1 : %1</source>
        <translation>1 : %1</translation>
    </message>
</context>
<context>
    <name>patrol::studio::StudyDock</name>
    <message>
        <location filename="../app/studio/StudyDock.cpp" line="46"/>
        <source>Patrol Count</source>
        <translation>Número de patrullas</translation>
    </message>
    <message>
        <location filename="../app/studio/StudyDock.cpp" line="59"/>
        <source>from N = </source>
        <translation>desde N = </translation>
    </message>
    <message>
        <location filename="../app/studio/StudyDock.cpp" line="60"/>
        <source>to </source>
        <translation>hasta </translation>
    </message>
    <message>
        <location filename="../app/studio/StudyDock.cpp" line="63"/>
        <source>Patrols:</source>
        <translation>Patrullas:</translation>
    </message>
    <message>
        <location filename="../app/studio/StudyDock.cpp" line="65"/>
        <source>best (highest σ)</source>
        <translation>mejor (mayor σ)</translation>
    </message>
    <message>
        <location filename="../app/studio/StudyDock.cpp" line="66"/>
        <source>random</source>
        <translation>aleatorio</translation>
    </message>
    <message>
        <location filename="../app/studio/StudyDock.cpp" line="67"/>
        <source>S&amp;tart:</source>
        <translation>I&amp;nicio:</translation>
    </message>
    <message>
        <location filename="../app/studio/StudyDock.cpp" line="71"/>
        <source>Episodes per N from a random start (the greedy from the best start is deterministic: 1)</source>
        <translation>Episodios por N desde un inicio aleatorio (el voraz desde el mejor inicio es determinista: 1)</translation>
    </message>
    <message>
        <location filename="../app/studio/StudyDock.cpp" line="72"/>
        <source>&amp;Episodes:</source>
        <translation>&amp;Episodios:</translation>
    </message>
    <message>
        <location filename="../app/studio/StudyDock.cpp" line="74"/>
        <source>Also a curve of the randomised planner: at each N, shifts drawn from a mix of near-optimal plans</source>
        <translation>También una curva del planificador aleatorizado: en cada N, turnos sorteados de una mezcla de planes casi óptimos</translation>
    </message>
    <message>
        <location filename="../app/studio/StudyDock.cpp" line="75"/>
        <source>Tar&amp;get coverage:</source>
        <translation>Co&amp;bertura objetivo:</translation>
    </message>
    <message>
        <location filename="../app/studio/StudyDock.cpp" line="82"/>
        <source>&amp;Run Study</source>
        <translation>&amp;Ejecutar estudio</translation>
    </message>
    <message>
        <location filename="../app/studio/StudyDock.cpp" line="83"/>
        <source>&amp;Cancel</source>
        <translation>&amp;Cancelar</translation>
    </message>
    <message>
        <location filename="../app/studio/StudyDock.cpp" line="94"/>
        <source>patrols N</source>
        <translation>patrullas N</translation>
    </message>
    <message>
        <location filename="../app/studio/StudyDock.cpp" line="95"/>
        <source>coverage W</source>
        <translation>cobertura W</translation>
    </message>
    <message>
        <location filename="../app/studio/StudyDock.cpp" line="136"/>
        <source>Study canceled.</source>
        <translation>Estudio cancelado.</translation>
    </message>
    <message>
        <location filename="../app/studio/StudyDock.cpp" line="249"/>
        <source>Randomised planner: %1</source>
        <translation>Planificador aleatorizado: %1</translation>
    </message>
    <message>
        <location filename="../app/studio/StudyDock.cpp" line="359"/>
        <source>Trained runs (each at the N it was trained for): %1.</source>
        <translation>Entrenamientos (cada uno con el N para el que se entrenó): %1.</translation>
    </message>
    <message>
        <location filename="../app/studio/StudyDock.cpp" line="363"/>
        <source>Left out: %1.</source>
        <translation>Excluidos: %1.</translation>
    </message>
    <message>
        <location filename="../app/studio/StudyDock.cpp" line="115"/>
        <source>knee of %1</source>
        <translation>codo de %1</translation>
    </message>
    <message>
        <location filename="../app/studio/StudyDock.cpp" line="204"/>
        <source>%1: no checkpoint</source>
        <translation>%1: sin punto de control</translation>
    </message>
    <message>
        <location filename="../app/studio/StudyDock.cpp" line="206"/>
        <source>%1: trained on another grid</source>
        <translation>%1: entrenado en otra cuadrícula</translation>
    </message>
    <message>
        <location filename="../app/studio/StudyDock.cpp" line="302"/>
        <source>%1 (W3…W20)</source>
        <translation>%1 (W3…W20)</translation>
    </message>
    <message>
        <location filename="../app/studio/StudyDock.cpp" line="334"/>
        <source>%1 at N = %2</source>
        <translation>%1 en N = %2</translation>
    </message>
    <message>
        <location filename="../app/studio/StudyDock.cpp" line="336"/>
        <source>knee of %1 at N = %2</source>
        <translation>codo de %1 en N = %2</translation>
    </message>
    <message>
        <location filename="../app/studio/StudyDock.cpp" line="338"/>
        <source>%1: none (more patrols keep paying off)</source>
        <translation>%1: ninguno (más patrullas siguen compensando)</translation>
    </message>
    <message>
        <location filename="../app/studio/StudyDock.cpp" line="346"/>
        <source>%1: not in N = %2…%3</source>
        <translation>%1: fuera de N = %2…%3</translation>
    </message>
    <message>
        <location filename="../app/studio/StudyDock.cpp" line="351"/>
        <source>N = %1: W3 %2</source>
        <translation>N = %1: W3 %2</translation>
    </message>
    <message>
        <location filename="../app/studio/StudyDock.cpp" line="351"/>
        <source>n/a</source>
        <translation>n/d</translation>
    </message>
    <message>
        <location filename="../app/studio/StudyDock.cpp" line="357"/>
        <source>Knee (circled): %1.</source>
        <translation>Codo (en un círculo): %1.</translation>
    </message>
</context>
<context>
    <name>patrol::studio::SweepListModel</name>
    <message>
        <location filename="../app/studio/SweepListModel.cpp" line="18"/>
        <source>done</source>
        <translation>hecho</translation>
    </message>
    <message>
        <location filename="../app/studio/SweepListModel.cpp" line="20"/>
        <source>running</source>
        <translation>en curso</translation>
    </message>
    <message>
        <location filename="../app/studio/SweepListModel.cpp" line="22"/>
        <source>partial</source>
        <translation>parcial</translation>
    </message>
    <message>
        <location filename="../app/studio/SweepListModel.cpp" line="24"/>
        <source>failed</source>
        <translation>fallido</translation>
    </message>
    <message>
        <location filename="../app/studio/SweepListModel.cpp" line="26"/>
        <source>missing</source>
        <translation>pendiente</translation>
    </message>
    <message>
        <location filename="../app/studio/SweepListModel.cpp" line="77"/>
        <source>Sweep / run</source>
        <translation>Barrido / entrenamiento</translation>
    </message>
    <message>
        <location filename="../app/studio/SweepListModel.cpp" line="79"/>
        <source>Configuration</source>
        <translation>Configuración</translation>
    </message>
    <message>
        <location filename="../app/studio/SweepListModel.cpp" line="81"/>
        <source>Seed</source>
        <translation>Semilla</translation>
    </message>
    <message>
        <location filename="../app/studio/SweepListModel.cpp" line="83"/>
        <source>Status</source>
        <translation>Estado</translation>
    </message>
    <message>
        <location filename="../app/studio/SweepListModel.cpp" line="85"/>
        <source>Env steps</source>
        <translation>Pasos de entorno</translation>
    </message>
    <message>
        <location filename="../app/studio/SweepListModel.cpp" line="87"/>
        <source>Best W3</source>
        <translation>Mejor W3</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/studio/SweepListModel.cpp" line="117"/>
        <source>%n run(s)</source>
        <translation>
            <numerusform>%n entrenamiento</numerusform>
            <numerusform>%n entrenamientos</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/studio/SweepListModel.cpp" line="120"/>
        <source>unreadable</source>
        <translation>ilegible</translation>
    </message>
    <message>
        <location filename="../app/studio/SweepListModel.cpp" line="124"/>
        <source>%1 %2</source>
        <translation>%1 %2</translation>
    </message>
    <message>
        <location filename="../app/studio/SweepListModel.cpp" line="158"/>
        <source>%1 of %2</source>
        <translation>%1 de %2</translation>
    </message>
    <message>
        <location filename="../app/studio/SweepListModel.cpp" line="161"/>
        <source>n/a</source>
        <translation>n/d</translation>
    </message>
</context>
<context>
    <name>patrol::studio::SweepPlanDialog</name>
    <message>
        <location filename="../app/studio/SweepPlanDialog.cpp" line="30"/>
        <source>Plan Sweep</source>
        <translation>Planificar barrido</translation>
    </message>
    <message>
        <location filename="../app/studio/SweepPlanDialog.cpp" line="32"/>
        <source>Train the Training panel&apos;s settings once per seed. The sweep runs here (Run Here in its window), with patrol sweep run, or as a Slurm job array (patrol sweep emit-slurm).</source>
        <translation>Entrenar la configuración del panel Entrenamiento una vez por semilla. El barrido se ejecuta aquí (Ejecutar aquí en su ventana), con patrol sweep run, o como un array de trabajos de Slurm (patrol sweep emit-slurm).</translation>
    </message>
    <message>
        <location filename="../app/studio/SweepPlanDialog.cpp" line="39"/>
        <source>Seeds separated by commas or spaces; a-b is every seed from a to b</source>
        <translation>Semillas separadas por comas o espacios; a-b son todas las semillas de a a b</translation>
    </message>
    <message>
        <location filename="../app/studio/SweepPlanDialog.cpp" line="40"/>
        <source>&amp;Seeds:</source>
        <translation>&amp;Semillas:</translation>
    </message>
    <message>
        <location filename="../app/studio/SweepPlanDialog.cpp" line="43"/>
        <source>&amp;Browse…</source>
        <translation>&amp;Examinar…</translation>
    </message>
    <message>
        <location filename="../app/studio/SweepPlanDialog.cpp" line="46"/>
        <source>&amp;Folder:</source>
        <translation>&amp;Carpeta:</translation>
    </message>
    <message>
        <location filename="../app/studio/SweepPlanDialog.cpp" line="50"/>
        <source>Fresh episodes each run&apos;s best checkpoint plays when the sweep is merged</source>
        <translation>Episodios nuevos que juega el mejor punto de control de cada entrenamiento al combinar el barrido</translation>
    </message>
    <message>
        <location filename="../app/studio/SweepPlanDialog.cpp" line="51"/>
        <source>Merge &amp;episodes:</source>
        <translation>&amp;Episodios de la combinación:</translation>
    </message>
    <message>
        <location filename="../app/studio/SweepPlanDialog.cpp" line="55"/>
        <source>The seed of those episodes: choose one that no run trains with</source>
        <translation>La semilla de esos episodios: elija una con la que no entrene ningún entrenamiento</translation>
    </message>
    <message>
        <location filename="../app/studio/SweepPlanDialog.cpp" line="56"/>
        <source>Merge see&amp;d:</source>
        <translation>Semi&amp;lla de la combinación:</translation>
    </message>
    <message>
        <location filename="../app/studio/SweepPlanDialog.cpp" line="66"/>
        <source>&amp;Plan</source>
        <translation>&amp;Planificar</translation>
    </message>
    <message>
        <location filename="../app/studio/SweepPlanDialog.cpp" line="72"/>
        <source>Sweep Folder</source>
        <translation>Carpeta del barrido</translation>
    </message>
    <message>
        <location filename="../app/studio/SweepPlanDialog.cpp" line="94"/>
        <source>Seeds: &quot;%1&quot; is not a seed (expected whole numbers from 0 to %2, or a range a-b)</source>
        <translation>Semillas: «%1» no es una semilla (se esperan números enteros de 0 a %2, o un intervalo a-b)</translation>
    </message>
    <message>
        <location filename="../app/studio/SweepPlanDialog.cpp" line="98"/>
        <location filename="../app/studio/SweepPlanDialog.cpp" line="103"/>
        <source>Seeds: %1 is past the largest seed, %2</source>
        <translation>Semillas: %1 supera la mayor semilla, %2</translation>
    </message>
    <message>
        <location filename="../app/studio/SweepPlanDialog.cpp" line="105"/>
        <source>Seeds: the range %1 runs backwards</source>
        <translation>Semillas: el intervalo %1 va hacia atrás</translation>
    </message>
    <message>
        <location filename="../app/studio/SweepPlanDialog.cpp" line="108"/>
        <source>Seeds: more than %1 seeds</source>
        <translation>Semillas: más de %1 semillas</translation>
    </message>
    <message>
        <location filename="../app/studio/SweepPlanDialog.cpp" line="111"/>
        <source>Seeds: %1 is listed twice</source>
        <translation>Semillas: %1 aparece dos veces</translation>
    </message>
    <message>
        <location filename="../app/studio/SweepPlanDialog.cpp" line="116"/>
        <source>Seeds: give at least one seed</source>
        <translation>Semillas: indique al menos una semilla</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/studio/SweepPlanDialog.cpp" line="144"/>
        <source>%n run(s) of %1.</source>
        <translation>
            <numerusform>%n entrenamiento de %1.</numerusform>
            <numerusform>%n entrenamientos de %1.</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/studio/SweepPlanDialog.cpp" line="156"/>
        <source>Folder: choose where the sweep goes</source>
        <translation>Carpeta: elija dónde va el barrido</translation>
    </message>
</context>
<context>
    <name>patrol::studio::SweepWindow</name>
    <message>
        <location filename="../app/studio/SweepWindow.cpp" line="34"/>
        <source>Sweep %1</source>
        <translation>Barrido %1</translation>
    </message>
    <message>
        <location filename="../app/studio/SweepWindow.cpp" line="50"/>
        <source>&amp;Run Here</source>
        <translation>&amp;Ejecutar aquí</translation>
    </message>
    <message>
        <location filename="../app/studio/SweepWindow.cpp" line="51"/>
        <source>Train the sweep&apos;s missing and partial runs on this computer, one after another</source>
        <translation>Entrenar en este ordenador los entrenamientos pendientes y parciales del barrido, uno tras otro</translation>
    </message>
    <message>
        <location filename="../app/studio/SweepWindow.cpp" line="52"/>
        <source>&amp;Cancel</source>
        <translation>&amp;Cancelar</translation>
    </message>
    <message>
        <location filename="../app/studio/SweepWindow.cpp" line="53"/>
        <source>Stop the run training now at its next iteration; it resumes from its checkpoint</source>
        <translation>Detener el entrenamiento en curso en su próxima iteración; se reanuda desde su punto de control</translation>
    </message>
    <message>
        <location filename="../app/studio/SweepWindow.cpp" line="54"/>
        <source>&amp;Merge</source>
        <translation>C&amp;ombinar</translation>
    </message>
    <message>
        <location filename="../app/studio/SweepWindow.cpp" line="55"/>
        <source>Evaluate every done run&apos;s best checkpoint on fresh episodes and write the table (merged.csv, .md, .tex, .json)</source>
        <translation>Evaluar el mejor punto de control de cada entrenamiento hecho en episodios nuevos y escribir la tabla (merged.csv, .md, .tex, .json)</translation>
    </message>
    <message>
        <location filename="../app/studio/SweepWindow.cpp" line="56"/>
        <source>Re&amp;fresh</source>
        <translation>Act&amp;ualizar</translation>
    </message>
    <message>
        <location filename="../app/studio/SweepWindow.cpp" line="57"/>
        <source>Read the sweep folder again (runs trained elsewhere, a cluster&apos;s results)</source>
        <translation>Leer de nuevo la carpeta del barrido (entrenamientos hechos en otro lugar, resultados de un clúster)</translation>
    </message>
    <message>
        <location filename="../app/studio/SweepWindow.cpp" line="78"/>
        <source>Table</source>
        <translation>Tabla</translation>
    </message>
    <message>
        <location filename="../app/studio/SweepWindow.cpp" line="83"/>
        <source>Curve:</source>
        <translation>Curva:</translation>
    </message>
    <message>
        <location filename="../app/studio/SweepWindow.cpp" line="85"/>
        <source>Mean episode reward</source>
        <translation>Recompensa media del episodio</translation>
    </message>
    <message>
        <location filename="../app/studio/SweepWindow.cpp" line="86"/>
        <source>W3 of the periodic evaluations</source>
        <translation>W3 de las evaluaciones periódicas</translation>
    </message>
    <message>
        <location filename="../app/studio/SweepWindow.cpp" line="88"/>
        <source>Save &amp;Plot…</source>
        <translation>Guardar &amp;gráfico…</translation>
    </message>
    <message>
        <location filename="../app/studio/SweepWindow.cpp" line="93"/>
        <source>env steps</source>
        <translation>pasos de entorno</translation>
    </message>
    <message>
        <location filename="../app/studio/SweepWindow.cpp" line="102"/>
        <source>Lines: the mean over the configuration&apos;s seeds. Bands: the lowest to the highest seed. Dashed: the greedy baseline.</source>
        <translation>Líneas: la media sobre las semillas de la configuración. Bandas: de la semilla más baja a la más alta. Discontinua: la referencia voraz.</translation>
    </message>
    <message>
        <location filename="../app/studio/SweepWindow.cpp" line="105"/>
        <source>Curves</source>
        <translation>Curvas</translation>
    </message>
    <message>
        <location filename="../app/studio/SweepWindow.cpp" line="115"/>
        <source>Save Plot</source>
        <translation>Guardar gráfico</translation>
    </message>
    <message>
        <location filename="../app/studio/SweepWindow.cpp" line="116"/>
        <source>PNG image (*.png);;SVG image (*.svg);;PDF (*.pdf)</source>
        <translation>Imagen PNG (*.png);;Imagen SVG (*.svg);;PDF (*.pdf)</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/studio/SweepWindow.cpp" line="175"/>
        <source>%n run(s)</source>
        <translation>
            <numerusform>%n entrenamiento</numerusform>
            <numerusform>%n entrenamientos</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/studio/SweepWindow.cpp" line="175"/>
        <source>%1 done</source>
        <translation>%1 hechos</translation>
    </message>
    <message>
        <location filename="../app/studio/SweepWindow.cpp" line="177"/>
        <source>%1 running</source>
        <translation>%1 en curso</translation>
    </message>
    <message>
        <location filename="../app/studio/SweepWindow.cpp" line="179"/>
        <source>%1 partial</source>
        <translation>%1 parciales</translation>
    </message>
    <message>
        <location filename="../app/studio/SweepWindow.cpp" line="181"/>
        <source>%1 failed</source>
        <translation>%1 fallidos</translation>
    </message>
    <message>
        <location filename="../app/studio/SweepWindow.cpp" line="183"/>
        <source>%1 missing</source>
        <translation>%1 pendientes</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/studio/SweepWindow.cpp" line="209"/>
        <source>Not merged yet: Merge evaluates the %n done run(s) on fresh episodes.</source>
        <translation>
            <numerusform>Aún sin combinar: Combinar evalúa el entrenamiento hecho en episodios nuevos.</numerusform>
            <numerusform>Aún sin combinar: Combinar evalúa los %n entrenamientos hechos en episodios nuevos.</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/studio/SweepWindow.cpp" line="210"/>
        <source>No run is done yet: Run Here, or run the sweep with patrol sweep run or on a cluster.</source>
        <translation>Aún no hay ningún entrenamiento hecho: Ejecutar aquí, o ejecute el barrido con patrol sweep run o en un clúster.</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/studio/SweepWindow.cpp" line="226"/>
        <source>Mean ± sd [min, max] over the seeds; each seed&apos;s best checkpoint on %n fresh episode(s)</source>
        <translation>
            <numerusform>Media ± de [mín., máx.] sobre las semillas; el mejor punto de control de cada semilla en %n episodio nuevo</numerusform>
            <numerusform>Media ± de [mín., máx.] sobre las semillas; el mejor punto de control de cada semilla en %n episodios nuevos</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/studio/SweepWindow.cpp" line="227"/>
        <source> of seed %1.</source>
        <translation> de la semilla %1.</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/studio/SweepWindow.cpp" line="230"/>
        <source>%n run(s) finished since this merge: Merge again to include them.</source>
        <translation>
            <numerusform>%n entrenamiento terminó después de esta combinación: combine de nuevo para incluirlo.</numerusform>
            <numerusform>%n entrenamientos terminaron después de esta combinación: combine de nuevo para incluirlos.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location filename="../app/studio/SweepWindow.cpp" line="232"/>
        <source>%n run(s) were not done when merged.</source>
        <translation>
            <numerusform>%n entrenamiento no estaba hecho al combinar.</numerusform>
            <numerusform>%n entrenamientos no estaban hechos al combinar.</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/studio/SweepWindow.cpp" line="240"/>
        <source>mean episode reward</source>
        <translation>recompensa media del episodio</translation>
    </message>
    <message>
        <location filename="../app/studio/SweepWindow.cpp" line="240"/>
        <source>W3 (periodic evaluation)</source>
        <translation>W3 (evaluación periódica)</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/studio/SweepWindow.cpp" line="245"/>
        <source>mean of %n seed(s)</source>
        <translation>
            <numerusform>media de %n semilla</numerusform>
            <numerusform>media de %n semillas</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location filename="../app/studio/SweepWindow.cpp" line="246"/>
        <source>%1 (%n seed(s))</source>
        <translation>
            <numerusform>%1 (%n semilla)</numerusform>
            <numerusform>%1 (%n semillas)</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/studio/SweepWindow.cpp" line="276"/>
        <source>greedy</source>
        <translation>voraz</translation>
    </message>
</context>
<context>
    <name>patrol::studio::SyntheticCityDialog</name>
    <message>
        <location filename="../app/studio/SyntheticCityDialog.cpp" line="32"/>
        <source>New Synthetic City</source>
        <translation>Nueva ciudad sintética</translation>
    </message>
    <message>
        <location filename="../app/studio/SyntheticCityDialog.cpp" line="37"/>
        <source>classroom (10 × 8 blocks, 600 crimes)</source>
        <translation>aula (10 × 8 manzanas, 600 delitos)</translation>
    </message>
    <message>
        <location filename="../app/studio/SyntheticCityDialog.cpp" line="38"/>
        <source>large (82 × 82 blocks, 20,000 crimes)</source>
        <translation>grande (82 × 82 manzanas, 20 000 delitos)</translation>
    </message>
    <message>
        <location filename="../app/studio/SyntheticCityDialog.cpp" line="39"/>
        <source>custom</source>
        <translation>personalizado</translation>
    </message>
    <message>
        <location filename="../app/studio/SyntheticCityDialog.cpp" line="40"/>
        <source>&amp;Preset:</source>
        <translation>&amp;Preajuste:</translation>
    </message>
    <message>
        <location filename="../app/studio/SyntheticCityDialog.cpp" line="43"/>
        <source>Street grid</source>
        <translation>Red de calles</translation>
    </message>
    <message>
        <location filename="../app/studio/SyntheticCityDialog.cpp" line="48"/>
        <source> east</source>
        <translation> al este</translation>
    </message>
    <message>
        <location filename="../app/studio/SyntheticCityDialog.cpp" line="51"/>
        <source> north</source>
        <translation> al norte</translation>
    </message>
    <message>
        <location filename="../app/studio/SyntheticCityDialog.cpp" line="54"/>
        <source>&amp;Blocks:</source>
        <translation>&amp;Manzanas:</translation>
    </message>
    <message>
        <location filename="../app/studio/SyntheticCityDialog.cpp" line="60"/>
        <location filename="../app/studio/SyntheticCityDialog.cpp" line="80"/>
        <source> m</source>
        <translation> m</translation>
    </message>
    <message>
        <location filename="../app/studio/SyntheticCityDialog.cpp" line="61"/>
        <source>Distance between parallel streets</source>
        <translation>Distancia entre calles paralelas</translation>
    </message>
    <message>
        <location filename="../app/studio/SyntheticCityDialog.cpp" line="62"/>
        <source>&amp;Spacing:</source>
        <translation>&amp;Separación:</translation>
    </message>
    <message>
        <location filename="../app/studio/SyntheticCityDialog.cpp" line="66"/>
        <source> %</source>
        <translation> %</translation>
    </message>
    <message>
        <location filename="../app/studio/SyntheticCityDialog.cpp" line="67"/>
        <source>Share of the blocks removed (parks, rail yards): their streets are dropped</source>
        <translation>Fracción de manzanas quitadas (parques, patios ferroviarios): se descartan sus calles</translation>
    </message>
    <message>
        <location filename="../app/studio/SyntheticCityDialog.cpp" line="68"/>
        <source>&amp;Removed blocks:</source>
        <translation>Manzanas &amp;quitadas:</translation>
    </message>
    <message>
        <location filename="../app/studio/SyntheticCityDialog.cpp" line="71"/>
        <source>Crimes</source>
        <translation>Delitos</translation>
    </message>
    <message>
        <location filename="../app/studio/SyntheticCityDialog.cpp" line="75"/>
        <source>0: every crime is background, spread uniformly over the streets</source>
        <translation>0: todos los delitos son de fondo, repartidos uniformemente por las calles</translation>
    </message>
    <message>
        <location filename="../app/studio/SyntheticCityDialog.cpp" line="76"/>
        <source>&amp;Hotspots:</source>
        <translation>&amp;Focos:</translation>
    </message>
    <message>
        <location filename="../app/studio/SyntheticCityDialog.cpp" line="81"/>
        <source>Gaussian σ of the crimes around a hotspot, per axis</source>
        <translation>σ gaussiana de los delitos alrededor de un foco, por eje</translation>
    </message>
    <message>
        <location filename="../app/studio/SyntheticCityDialog.cpp" line="82"/>
        <source>S&amp;pread:</source>
        <translation>D&amp;ispersión:</translation>
    </message>
    <message>
        <location filename="../app/studio/SyntheticCityDialog.cpp" line="86"/>
        <source>&amp;Crimes:</source>
        <translation>&amp;Delitos:</translation>
    </message>
    <message>
        <location filename="../app/studio/SyntheticCityDialog.cpp" line="89"/>
        <source>The same parameters and seed always give the same city</source>
        <translation>Los mismos parámetros y la misma semilla dan siempre la misma ciudad</translation>
    </message>
    <message>
        <location filename="../app/studio/SyntheticCityDialog.cpp" line="90"/>
        <source>S&amp;eed:</source>
        <translation>S&amp;emilla:</translation>
    </message>
    <message>
        <location filename="../app/studio/SyntheticCityDialog.cpp" line="93"/>
        <source>Generate into</source>
        <translation>Generar en</translation>
    </message>
    <message>
        <location filename="../app/studio/SyntheticCityDialog.cpp" line="98"/>
        <source>&amp;Browse…</source>
        <translation>E&amp;xaminar…</translation>
    </message>
    <message>
        <location filename="../app/studio/SyntheticCityDialog.cpp" line="101"/>
        <source>&amp;Folder:</source>
        <translation>&amp;Carpeta:</translation>
    </message>
    <message>
        <location filename="../app/studio/SyntheticCityDialog.cpp" line="105"/>
        <source>NAME.gpkg (streets, crimes, zone) and NAME.patrolproj are written in the folder</source>
        <translation>NOMBRE.gpkg (calles, delitos, zona) y NOMBRE.patrolproj se escriben en la carpeta</translation>
    </message>
    <message>
        <location filename="../app/studio/SyntheticCityDialog.cpp" line="106"/>
        <source>&amp;Name:</source>
        <translation>&amp;Nombre:</translation>
    </message>
    <message>
        <location filename="../app/studio/SyntheticCityDialog.cpp" line="110"/>
        <source>&amp;Generate</source>
        <translation>&amp;Generar</translation>
    </message>
    <message>
        <location filename="../app/studio/SyntheticCityDialog.cpp" line="260"/>
        <source>%1 × %2 km, %3 street features, %4 blocks removed, %5 crimes (%6 background) around %7 hotspots; the zone is the city less %8 m at the edges.</source>
        <translation>%1 × %2 km, %3 entidades de calles, %4 manzanas quitadas, %5 delitos (%6 de fondo) alrededor de %7 focos; la zona es la ciudad menos %8 m en los bordes.</translation>
    </message>
    <message>
        <location filename="../app/studio/SyntheticCityDialog.cpp" line="140"/>
        <source>Generate Into</source>
        <translation>Generar en</translation>
    </message>
</context>
<context>
    <name>patrol::studio::SyntheticCityPreview</name>
    <message>
        <location filename="../app/studio/SyntheticCityPreview.cpp" line="30"/>
        <source>Generating the preview…</source>
        <translation>Generando la vista previa…</translation>
    </message>
</context>
<context>
    <name>patrol::studio::TeachingDock</name>
    <message>
        <location filename="../app/studio/TeachingDock.cpp" line="18"/>
        <source>Teaching</source>
        <translation>Enseñanza</translation>
    </message>
    <message>
        <location filename="../app/studio/TeachingDock.cpp" line="33"/>
        <source>Mesa sample (Arizona, USA)</source>
        <translation>Muestra de Mesa (Arizona, EE. UU.)</translation>
    </message>
    <message>
        <location filename="../app/studio/TeachingDock.cpp" line="34"/>
        <source>Synthetic city (no data files)</source>
        <translation>Ciudad sintética (sin archivos de datos)</translation>
    </message>
    <message>
        <location filename="../app/studio/TeachingDock.cpp" line="37"/>
        <source>The data of the lesson: the bundled Mesa sample, or a seeded synthetic city for a class without data</source>
        <translation>Los datos de la lección: la muestra de Mesa incluida, o una ciudad sintética con semilla para una clase sin datos</translation>
    </message>
    <message>
        <location filename="../app/studio/TeachingDock.cpp" line="38"/>
        <source>&amp;Data:</source>
        <translation>&amp;Datos:</translation>
    </message>
    <message>
        <location filename="../app/studio/TeachingDock.cpp" line="72"/>
        <source>◀ Step back</source>
        <translation>◀ Paso atrás</translation>
    </message>
    <message>
        <location filename="../app/studio/TeachingDock.cpp" line="74"/>
        <source>Move the shift back by one step (10 minutes)</source>
        <translation>Retroceder el turno un paso (10 minutos)</translation>
    </message>
    <message>
        <location filename="../app/studio/TeachingDock.cpp" line="75"/>
        <source>Step ▶</source>
        <translation>Paso ▶</translation>
    </message>
    <message>
        <location filename="../app/studio/TeachingDock.cpp" line="77"/>
        <source>Move the shift on by one step (10 minutes)</source>
        <translation>Avanzar el turno un paso (10 minutos)</translation>
    </message>
    <message>
        <location filename="../app/studio/TeachingDock.cpp" line="83"/>
        <source>Back</source>
        <translation>Atrás</translation>
    </message>
    <message>
        <location filename="../app/studio/TeachingDock.cpp" line="85"/>
        <source>Next</source>
        <translation>Siguiente</translation>
    </message>
    <message>
        <location filename="../app/studio/TeachingDock.cpp" line="136"/>
        <source>Done</source>
        <translation>Hecho</translation>
    </message>
    <message>
        <location filename="../app/studio/TeachingDock.cpp" line="138"/>
        <source>Done. Press Next for the next step.</source>
        <translation>Hecho. Pulse Siguiente para pasar al paso siguiente.</translation>
    </message>
    <message>
        <location filename="../app/studio/TeachingDock.cpp" line="139"/>
        <source>Done. This was the last step of the lesson.</source>
        <translation>Hecho. Este era el último paso de la lección.</translation>
    </message>
</context>
<context>
    <name>patrol::studio::TeachingLesson</name>
    <message>
        <location filename="../app/studio/TeachingLesson.cpp" line="110"/>
        <source>1. Data</source>
        <translation>1. Datos</translation>
    </message>
    <message>
        <location filename="../app/studio/TeachingLesson.cpp" line="111"/>
        <source>&lt;p&gt;A patrol plan starts from two layers: the city&apos;s &lt;b&gt;streets&lt;/b&gt; and its &lt;b&gt;crime records&lt;/b&gt; (points with a date and a type).&lt;/p&gt;&lt;p&gt;Patrols can only walk where there are streets. Every crime is attached to the streets near it, so that busy corners weigh more than empty blocks.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Un plan de patrullaje parte de dos capas: las &lt;b&gt;calles&lt;/b&gt; de la ciudad y sus &lt;b&gt;registros de delitos&lt;/b&gt; (puntos con una fecha y un tipo).&lt;/p&gt;&lt;p&gt;Las patrullas solo pueden recorrer lugares donde hay calles. Cada delito se asocia a las calles cercanas, de modo que las esquinas concurridas pesan más que las manzanas vacías.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../app/studio/TeachingLesson.cpp" line="114"/>
        <source>Open the data</source>
        <translation>Abrir los datos</translation>
    </message>
    <message>
        <location filename="../app/studio/TeachingLesson.cpp" line="115"/>
        <source>2. Patrol zone</source>
        <translation>2. Zona de patrulla</translation>
    </message>
    <message>
        <location filename="../app/studio/TeachingLesson.cpp" line="116"/>
        <source>&lt;p&gt;A &lt;b&gt;zone&lt;/b&gt; is the area that one shift of N patrols covers. Here the lesson imports a zone; you can also draw your own with &lt;i&gt;Zone › Draw Zone&lt;/i&gt; (Ctrl+D): click the corners, press Enter.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Una &lt;b&gt;zona&lt;/b&gt; es el área que cubre un turno de N patrullas. Aquí la lección importa una zona; también puede dibujar la suya con &lt;i&gt;Zona › Dibujar zona&lt;/i&gt; (Ctrl+D): haga clic en las esquinas y pulse Intro.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../app/studio/TeachingLesson.cpp" line="118"/>
        <source>Add the zone</source>
        <translation>Añadir la zona</translation>
    </message>
    <message>
        <location filename="../app/studio/TeachingLesson.cpp" line="119"/>
        <source>3. Grid and heat map</source>
        <translation>3. Cuadrícula y mapa de calor</translation>
    </message>
    <message>
        <location filename="../app/studio/TeachingLesson.cpp" line="120"/>
        <source>&lt;p&gt;The zone is cut into &lt;b&gt;50 m cells&lt;/b&gt;. Cells without a street are removed; the others become the nodes of a graph, each linked to its 8 neighbours.&lt;/p&gt;&lt;p&gt;The colour of a cell is its weight &lt;b&gt;σ&lt;/b&gt;, the crimes expected there: the heat map. The patrols&apos; task is to visit the hottest cells during one shift of 50 steps of 10 minutes (50 × 10 min = 8 h 20 min).&lt;/p&gt;</source>
        <translation>&lt;p&gt;La zona se divide en &lt;b&gt;celdas de 50 m&lt;/b&gt;. Las celdas sin calles se eliminan; las demás se convierten en los nodos de un grafo, cada uno unido a sus 8 vecinos.&lt;/p&gt;&lt;p&gt;El color de una celda es su peso &lt;b&gt;σ&lt;/b&gt;, los delitos esperados en ella: el mapa de calor. La tarea de las patrullas es visitar las celdas más calientes durante un turno de 50 pasos de 10 minutos (50 × 10 min = 8 h 20 min).&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../app/studio/TeachingLesson.cpp" line="124"/>
        <source>Build the grid</source>
        <translation>Construir la cuadrícula</translation>
    </message>
    <message>
        <location filename="../app/studio/TeachingLesson.cpp" line="125"/>
        <source>4. Greedy patrols</source>
        <translation>4. Patrullas voraces</translation>
    </message>
    <message>
        <location filename="../app/studio/TeachingLesson.cpp" line="126"/>
        <source>&lt;p&gt;The &lt;b&gt;greedy baseline&lt;/b&gt;: at every step each patrol moves to the neighbouring cell with the most remaining crime value σ / visits. It starts on the hottest cells.&lt;/p&gt;&lt;p&gt;Press &lt;b&gt;Step&lt;/b&gt; to move the shift on by 10 minutes. Select a patrol in the Replay panel: its &lt;b&gt;observation box&lt;/b&gt; is what it sees around itself (crimes and visits), its &lt;b&gt;action mask&lt;/b&gt; the moves the streets allow, and the &lt;b&gt;reward&lt;/b&gt; of its last move is split into its terms.&lt;/p&gt;</source>
        <translation>&lt;p&gt;La &lt;b&gt;referencia voraz&lt;/b&gt;: en cada paso, cada patrulla se mueve a la celda vecina con mayor valor de delito restante σ / visitas. Parte de las celdas más calientes.&lt;/p&gt;&lt;p&gt;Pulse &lt;b&gt;Paso&lt;/b&gt; para avanzar el turno 10 minutos. Seleccione una patrulla en el panel Reproducción: su &lt;b&gt;caja de observación&lt;/b&gt; es lo que ve a su alrededor (delitos y visitas); su &lt;b&gt;máscara de acciones&lt;/b&gt;, los movimientos que permiten las calles; y la &lt;b&gt;recompensa&lt;/b&gt; de su último movimiento se desglosa en sus términos.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../app/studio/TeachingLesson.cpp" line="131"/>
        <source>Show a greedy shift</source>
        <translation>Mostrar un turno voraz</translation>
    </message>
    <message>
        <location filename="../app/studio/TeachingLesson.cpp" line="132"/>
        <source>5. Learning to cooperate</source>
        <translation>5. Aprender a cooperar</translation>
    </message>
    <message>
        <location filename="../app/studio/TeachingLesson.cpp" line="133"/>
        <source>&lt;p&gt;Now the patrols &lt;b&gt;learn&lt;/b&gt; a shared policy by trial and error (VDPPO, multi-agent PPO with value decomposition). Each patrol is rewarded for reaching cells with remaining value, with a bonus for first visits and a penalty for low-value cells, plus the sum of everyone&apos;s rewards: the team term that makes them spread out.&lt;/p&gt;&lt;p&gt;Watch the reward curve rise in the Training panel. Its vertical axis is the reward of a whole shift, summed over all patrols and all 50 steps (the mean over the shifts played since the last point, with the lowest and highest as a band): the higher it is, the more crime value the patrols reached together. This short run takes about a minute; real plans train for longer.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Ahora las patrullas &lt;b&gt;aprenden&lt;/b&gt; una política compartida por ensayo y error (VDPPO, PPO multiagente con descomposición del valor). Cada patrulla recibe una recompensa por llegar a celdas con valor restante, con una bonificación por las primeras visitas y una penalización por las celdas de poco valor, más la suma de las recompensas de todas: el término de equipo que hace que se repartan.&lt;/p&gt;&lt;p&gt;Observe cómo sube la curva de recompensa en el panel Entrenamiento. Su eje vertical es la recompensa de un turno completo, sumada sobre todas las patrullas y los 50 pasos (la media de los turnos jugados desde el punto anterior, con el mínimo y el máximo como banda): cuanto más alta, más valor delictivo alcanzaron juntas las patrullas. Este entrenamiento corto dura alrededor de un minuto; los planes reales se entrenan durante más tiempo.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../app/studio/TeachingLesson.cpp" line="141"/>
        <source>Start a short training</source>
        <translation>Iniciar un entrenamiento corto</translation>
    </message>
    <message>
        <location filename="../app/studio/TeachingLesson.cpp" line="142"/>
        <source>6. Replay the learned routes</source>
        <translation>6. Reproducir las rutas aprendidas</translation>
    </message>
    <message>
        <location filename="../app/studio/TeachingLesson.cpp" line="143"/>
        <source>&lt;p&gt;The learned patrols over the same shift. Their routes change from episode to episode (the policy is stochastic): that makes them harder to predict. Step through it and compare the reward terms with the greedy&apos;s.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Las patrullas entrenadas en el mismo turno. Sus rutas cambian de un episodio a otro (la política es estocástica): eso las hace más difíciles de predecir. Avance paso a paso y compare los términos de la recompensa con los de la voraz.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../app/studio/TeachingLesson.cpp" line="146"/>
        <source>Replay the trained patrols</source>
        <translation>Reproducir las patrullas entrenadas</translation>
    </message>
    <message>
        <location filename="../app/studio/TeachingLesson.cpp" line="147"/>
        <source>7. Compare</source>
        <translation>7. Comparar</translation>
    </message>
    <message>
        <location filename="../app/studio/TeachingLesson.cpp" line="148"/>
        <source>&lt;p&gt;The &lt;b&gt;coverage index W&lt;sub&gt;ψ&lt;/sub&gt;&lt;/b&gt; is the share of the top ψ % crime cells (ψ = 3, 5, 10, 20) that the patrols visited in the shift; &lt;b&gt;entropy&lt;/b&gt; measures how unpredictable the routes are. The table puts the learned policy beside the greedy baseline, as in the paper.&lt;/p&gt;</source>
        <translation>&lt;p&gt;El &lt;b&gt;índice de cobertura W&lt;sub&gt;ψ&lt;/sub&gt;&lt;/b&gt; es la fracción del ψ % de celdas con más delitos (ψ = 3, 5, 10, 20) que las patrullas visitaron en el turno; la &lt;b&gt;entropía&lt;/b&gt; mide cuán impredecibles son las rutas. La tabla pone la política aprendida junto a la referencia voraz, como en el artículo.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../app/studio/TeachingLesson.cpp" line="151"/>
        <source>Evaluate both</source>
        <translation>Evaluar ambas</translation>
    </message>
    <message>
        <location filename="../app/studio/TeachingLesson.cpp" line="152"/>
        <source>8. The best possible</source>
        <translation>8. Lo mejor posible</translation>
    </message>
    <message>
        <location filename="../app/studio/TeachingLesson.cpp" line="153"/>
        <source>&lt;p&gt;Is a W of 0.89 good? The &lt;b&gt;planner&lt;/b&gt; searches the best routes the patrols could drive from the same starts and proves an &lt;b&gt;upper bound&lt;/b&gt;: no routes, so no policy, can cover more of the top cells. Each policy&apos;s &lt;b&gt;share of achievable&lt;/b&gt; is its W divided by the bound&apos;s: 1.000 is the best possible.&lt;/p&gt;</source>
        <translation>&lt;p&gt;¿Es buena una W de 0.89? El &lt;b&gt;planificador&lt;/b&gt; busca las mejores rutas que las patrullas podrían recorrer desde los mismos inicios y demuestra una &lt;b&gt;cota superior&lt;/b&gt;: ninguna ruta, y por tanto ninguna política, puede cubrir más de las celdas principales. La &lt;b&gt;fracción de lo alcanzable&lt;/b&gt; de cada política es su W dividida por la de la cota: 1.000 es lo mejor posible.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../app/studio/TeachingLesson.cpp" line="156"/>
        <source>Plan and bound</source>
        <translation>Planificar y acotar</translation>
    </message>
    <message>
        <location filename="../app/studio/TeachingLesson.cpp" line="216"/>
        <source>The Mesa sample data is missing (%1): run scripts/setup.sh, or choose the synthetic city</source>
        <translation>Faltan los datos de la muestra de Mesa (%1): ejecute scripts/setup.sh o elija la ciudad sintética</translation>
    </message>
    <message>
        <location filename="../app/studio/TeachingLesson.cpp" line="220"/>
        <source>Lesson: %1</source>
        <translation>Lección: %1</translation>
    </message>
    <message>
        <location filename="../app/studio/TeachingLesson.cpp" line="223"/>
        <source>Cannot create the lesson folder %1</source>
        <translation>No se puede crear la carpeta de la lección %1</translation>
    </message>
    <message>
        <location filename="../app/studio/TeachingLesson.cpp" line="230"/>
        <source>Lesson: synthetic city</source>
        <translation>Lección: ciudad sintética</translation>
    </message>
    <message>
        <location filename="../app/studio/TeachingLesson.cpp" line="244"/>
        <source>Open the data first (step 1)</source>
        <translation>Abra primero los datos (paso 1)</translation>
    </message>
    <message>
        <location filename="../app/studio/TeachingLesson.cpp" line="253"/>
        <source>The zone could not be added</source>
        <translation>No se pudo añadir la zona</translation>
    </message>
    <message>
        <location filename="../app/studio/TeachingLesson.cpp" line="259"/>
        <source>Add a zone first (step 2)</source>
        <translation>Añada primero una zona (paso 2)</translation>
    </message>
    <message>
        <location filename="../app/studio/TeachingLesson.cpp" line="267"/>
        <location filename="../app/studio/TeachingLesson.cpp" line="288"/>
        <location filename="../app/studio/TeachingLesson.cpp" line="328"/>
        <source>Build the grid first (step 3)</source>
        <translation>Construya primero la cuadrícula (paso 3)</translation>
    </message>
    <message>
        <location filename="../app/studio/TeachingLesson.cpp" line="299"/>
        <source>The training could not start</source>
        <translation>No se pudo iniciar el entrenamiento</translation>
    </message>
    <message>
        <location filename="../app/studio/TeachingLesson.cpp" line="305"/>
        <location filename="../app/studio/TeachingLesson.cpp" line="319"/>
        <source>Train a policy first (step 5)</source>
        <translation>Entrene primero una política (paso 5)</translation>
    </message>
    <message>
        <location filename="../app/studio/TeachingLesson.cpp" line="307"/>
        <location filename="../app/studio/TeachingLesson.cpp" line="321"/>
        <location filename="../app/studio/TeachingLesson.cpp" line="330"/>
        <source>Wait for the training to finish (step 5)</source>
        <translation>Espere a que termine el entrenamiento (paso 5)</translation>
    </message>
    <message>
        <location filename="../app/studio/TeachingLesson.cpp" line="346"/>
        <source>The evaluation could not start</source>
        <translation>No se pudo iniciar la evaluación</translation>
    </message>
</context>
<context>
    <name>patrol::studio::TrainingDock</name>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="64"/>
        <source>env steps</source>
        <translation>pasos de entorno</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="96"/>
        <source>Training</source>
        <translation>Entrenamiento</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="108"/>
        <source>&amp;Algorithm:</source>
        <translation>&amp;Algoritmo:</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="110"/>
        <source>lean (for this CPU)</source>
        <translation>ligero (para esta CPU)</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="111"/>
        <source>paper (§7, slow on a CPU)</source>
        <translation>artículo (§7, lento en una CPU)</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="112"/>
        <source>&amp;Preset:</source>
        <translation>&amp;Preajuste:</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="118"/>
        <source>N = </source>
        <translation>N = </translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="122"/>
        <source>L = </source>
        <translation>L = </translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="125"/>
        <source>Patrols, line of sight:</source>
        <translation>Patrullas, línea de visión:</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="127"/>
        <source>best (highest σ)</source>
        <translation>mejor (mayor σ)</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="128"/>
        <source>random</source>
        <translation>aleatorio</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="129"/>
        <source>S&amp;tart:</source>
        <translation>I&amp;nicio:</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="135"/>
        <source>ν = </source>
        <translation>ν = </translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="139"/>
        <source>η = </source>
        <translation>η = </translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="143"/>
        <source>α = </source>
        <translation>α = </translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="146"/>
        <source>Reward:</source>
        <translation>Recompensa:</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="151"/>
        <source>seed </source>
        <translation>semilla </translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="155"/>
        <source> k steps</source>
        <translation> k pasos</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="156"/>
        <source>Training budget in thousands of env steps (one env step moves all N patrols once)</source>
        <translation>Presupuesto de entrenamiento en miles de pasos de entorno (un paso de entorno mueve una vez las N patrullas)</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/studio/TrainingDock.cpp" line="161"/>
        <source> thread(s)</source>
        <comment>threads spin box suffix</comment>
        <translation>
            <numerusform> hilo</numerusform>
            <numerusform> hilos</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="235"/>
        <source>Canceled after %1 env steps; the checkpoint of the last complete iteration is in %2</source>
        <translation>Cancelado tras %1 pasos de entorno; el punto de control de la última iteración completa está en %2</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="166"/>
        <source>Seed, budget, threads:</source>
        <translation>Semilla, presupuesto, hilos:</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="170"/>
        <source>&amp;Start</source>
        <translation>&amp;Iniciar</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="171"/>
        <location filename="../app/studio/TrainingDock.cpp" line="407"/>
        <source>&amp;Pause</source>
        <translation>&amp;Pausar</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="172"/>
        <source>&amp;Cancel</source>
        <translation>&amp;Cancelar</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="195"/>
        <source>Save &amp;Plot…</source>
        <translation>Guardar &amp;gráfico…</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="186"/>
        <source>episode reward</source>
        <translation>recompensa del episodio</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="173"/>
        <source>Plan S&amp;weep…</source>
        <translation>Planificar &amp;barrido…</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="174"/>
        <source>Plan these settings with a list of seeds, to run here, with patrol sweep run or on a cluster</source>
        <translation>Planificar esta configuración con una lista de semillas, para ejecutarla aquí, con patrol sweep run o en un clúster</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="187"/>
        <source>loss, entropy, KL</source>
        <translation>pérdida, entropía, KL</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="188"/>
        <source>coverage W</source>
        <translation>cobertura W</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="189"/>
        <source>Reward</source>
        <translation>Recompensa</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="190"/>
        <source>Losses</source>
        <translation>Pérdidas</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="191"/>
        <source>Coverage</source>
        <translation>Cobertura</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="202"/>
        <source>max</source>
        <translation>máx.</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="203"/>
        <source>min</source>
        <translation>mín.</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="206"/>
        <source>mean</source>
        <translation>media</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="207"/>
        <source>policy loss</source>
        <translation>pérdida de la política</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="208"/>
        <location filename="../app/studio/TrainingDock.cpp" line="213"/>
        <source>value loss</source>
        <translation>pérdida del valor</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="209"/>
        <source>entropy</source>
        <translation>entropía</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="210"/>
        <source>KL</source>
        <translation>KL</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="219"/>
        <source>%1 greedy</source>
        <translation>%1 voraz</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="237"/>
        <source>Finished: %1 env steps, W3 %2 (greedy %3)</source>
        <translation>Terminado: %1 pasos de entorno, W3 %2 (voraz %3)</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="281"/>
        <source>Save Plot</source>
        <translation>Guardar gráfico</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="281"/>
        <source>training.png</source>
        <translation>entrenamiento.png</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="282"/>
        <source>PNG image (*.png);;SVG image (*.svg);;PDF (*.pdf)</source>
        <translation>Imagen PNG (*.png);;Imagen SVG (*.svg);;PDF (*.pdf)</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="324"/>
        <source>%1 %2, N %3, L %4, %5 start, %6 env steps each</source>
        <translation>%1 %2, N %3, L %4, inicio %5, %6 pasos de entorno cada uno</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="396"/>
        <source>Run %1 (read-only): %2 of %3 env steps, best W3 %4 (greedy %5). Start trains a new run with these settings.</source>
        <translation>Entrenamiento %1 (solo lectura): %2 de %3 pasos de entorno, mejor W3 %4 (voraz %5). Iniciar entrena uno nuevo con esta configuración.</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="398"/>
        <location filename="../app/studio/TrainingDock.cpp" line="399"/>
        <source>n/a</source>
        <translation>n/d</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="407"/>
        <source>&amp;Resume</source>
        <translation>&amp;Reanudar</translation>
    </message>
    <message>
        <location filename="../app/studio/TrainingDock.cpp" line="421"/>
        <source>%1 of %2 env steps · %3 env-steps/s · ETA %4:%5</source>
        <translation>%1 de %2 pasos de entorno · %3 pasos/s · tiempo restante %4:%5</translation>
    </message>
    <message>
        <location filename="../app/studio/PlotFile.cpp" line="49"/>
        <source>Save plot: cannot write %1 (expected a .png, .svg or .pdf file in a writable folder)</source>
        <translation>Guardar gráfico: no se puede escribir %1 (se esperaba un archivo .png, .svg o .pdf en una carpeta con permiso de escritura)</translation>
    </message>
</context>
<context>
    <name>patrol::studio::ZoneEditor</name>
    <message>
        <location filename="../app/studio/ZoneEditor.cpp" line="25"/>
        <source>Draw zone: open the streets first (File &gt; Open Streets), so that the studio knows where and in which CRS to draw</source>
        <translation>Dibujar zona: abra primero las calles (Archivo &gt; Abrir calles), para que el estudio sepa dónde y en qué SRC dibujar</translation>
    </message>
    <message>
        <location filename="../app/studio/ZoneEditor.cpp" line="30"/>
        <source>Zone %1</source>
        <translation>Zona %1</translation>
    </message>
    <message>
        <location filename="../app/studio/ZoneEditor.cpp" line="60"/>
        <location filename="../app/studio/ZoneEditor.cpp" line="79"/>
        <source>Import zone: the file %1 does not exist</source>
        <translation>Importar zona: el archivo %1 no existe</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/studio/ZoneEditor.cpp" line="83"/>
        <source>Import %n zone(s)</source>
        <translation>
            <numerusform>Importar %n zona</numerusform>
            <numerusform>Importar %n zonas</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/studio/ZoneEditor.cpp" line="104"/>
        <source>Rename zone to “%1”</source>
        <translation>Renombrar la zona a «%1»</translation>
    </message>
</context>
<context>
    <name>patrol::studio::ZoneImportDialog</name>
    <message>
        <location filename="../app/studio/ZoneImportDialog.cpp" line="23"/>
        <source>Import Zones — %1</source>
        <translation>Importar zonas — %1</translation>
    </message>
    <message>
        <location filename="../app/studio/ZoneImportDialog.cpp" line="23"/>
        <source>Audit Areas — %1</source>
        <translation>Áreas de la auditoría — %1</translation>
    </message>
    <message>
        <location filename="../app/studio/ZoneImportDialog.cpp" line="28"/>
        <source>&amp;Name zones by:</source>
        <translation>&amp;Nombrar las zonas por:</translation>
    </message>
    <message>
        <location filename="../app/studio/ZoneImportDialog.cpp" line="28"/>
        <source>&amp;Name areas by:</source>
        <translation>&amp;Nombrar las áreas por:</translation>
    </message>
    <message>
        <location filename="../app/studio/ZoneImportDialog.cpp" line="31"/>
        <source>A numeric attribute, such as the population, that the patrol share of each area is compared with</source>
        <translation>Un atributo numérico, como la población, con el que se compara la parte de patrulla de cada área</translation>
    </message>
    <message>
        <location filename="../app/studio/ZoneImportDialog.cpp" line="33"/>
        <source>&amp;Weigh areas by:</source>
        <translation>&amp;Ponderar las áreas por:</translation>
    </message>
    <message>
        <location filename="../app/studio/ZoneImportDialog.cpp" line="39"/>
        <source>Zone</source>
        <translation>Zona</translation>
    </message>
    <message>
        <location filename="../app/studio/ZoneImportDialog.cpp" line="39"/>
        <source>Area</source>
        <translation>Área</translation>
    </message>
    <message>
        <location filename="../app/studio/ZoneImportDialog.cpp" line="39"/>
        <source>Parts</source>
        <translation>Partes</translation>
    </message>
    <message>
        <location filename="../app/studio/ZoneImportDialog.cpp" line="43"/>
        <source>All</source>
        <translation>Todas</translation>
    </message>
    <message>
        <location filename="../app/studio/ZoneImportDialog.cpp" line="44"/>
        <source>None</source>
        <translation>Ninguna</translation>
    </message>
    <message>
        <location filename="../app/studio/ZoneImportDialog.cpp" line="128"/>
        <source>(no value)</source>
        <translation>(sin valor)</translation>
    </message>
    <message>
        <location filename="../app/studio/ZoneImportDialog.cpp" line="130"/>
        <source>%1 km²</source>
        <translation>%1 km²</translation>
    </message>
    <message>
        <location filename="../app/studio/ZoneImportDialog.cpp" line="130"/>
        <source>unknown</source>
        <translation>desconocida</translation>
    </message>
    <message>
        <location filename="../app/studio/ZoneImportDialog.cpp" line="141"/>
        <source>Another polygon has the same name under “%1”; choose an attribute whose values are unique</source>
        <translation>Otro polígono tiene el mismo nombre en “%1”; elija un atributo con valores únicos</translation>
    </message>
    <message>
        <location filename="../app/studio/ZoneImportDialog.cpp" line="144"/>
        <source>This zone has %1 separate parts; a patrol zone must be one polygon</source>
        <translation>Esta zona tiene %1 partes separadas; una zona de patrulla debe ser un solo polígono</translation>
    </message>
    <message>
        <location filename="../app/studio/ZoneImportDialog.cpp" line="153"/>
        <source>%1 polygons have a missing or repeated “%2” and cannot be told apart.</source>
        <translation>%1 polígonos tienen “%2” vacío o repetido y no se pueden distinguir.</translation>
    </message>
    <message>
        <location filename="../app/studio/ZoneImportDialog.cpp" line="155"/>
        <source>%1 polygons have several parts and are skipped.</source>
        <translation>%1 polígonos tienen varias partes y se omiten.</translation>
    </message>
    <message>
        <location filename="../app/studio/ZoneImportDialog.cpp" line="157"/>
        <source>%1 features without a polygon are not listed.</source>
        <translation>%1 entidades sin polígono no se muestran.</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/studio/ZoneImportDialog.cpp" line="167"/>
        <source>&amp;Use %n area(s)</source>
        <translation>
            <numerusform>&amp;Usar %n área</numerusform>
            <numerusform>&amp;Usar %n áreas</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location filename="../app/studio/ZoneImportDialog.cpp" line="172"/>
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
