<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>org.patrolstudio.PatrolStudio</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>LicenseRef-proprietary</project_license>
  <name>PatrolStudio</name>
  <summary>Plan coordinated, unpredictable police patrol routes</summary>
  <description>
    <p>
      PatrolStudio turns a city's street network and crime records into a graph of walkable 50 m
      street cells, trains a shared patrol policy with multi-agent reinforcement learning (VDPPO,
      IPPO, MAPPO), compares it with a greedy baseline and reports the coverage of the top crime
      cells and the entropy of the routes.
    </p>
    <p>
      Routes replay over a heat map and export to PDF, PNG, SVG, CSV, GeoJSON, GPX and GeoPackage.
      A teaching mode walks a class through the method step by step.
    </p>
  </description>
  <launchable type="desktop-id">org.patrolstudio.PatrolStudio.desktop</launchable>
  <categories>
    <category>Education</category>
    <category>Science</category>
  </categories>
  <provides>
    <binary>patrol-studio</binary>
    <binary>patrol</binary>
  </provides>
  <releases>
    <release version="0.1.0" date="2026-12-17"/>
  </releases>
  <content_rating type="oars-1.1"/>
</component>
