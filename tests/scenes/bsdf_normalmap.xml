<?xml version="1.0" encoding="utf-8"?>
<!-- Perturbed shading frames: normalmap (a bitmap of domes, raw, on a rough-plastic panel and under a mirror sphere; a constant tilted normal on a diffuse panel) and bumpmap (a bitmap height field of ridges on a diffuse sphere, on rough copper and on a cube's faces, with `scale`), each over Mitsuba's dp_du and dp_dv. Compared with Mitsuba 3 by scripts/compare-mitsuba (tests/scenes/README.md). -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="res_x" value="64"/>
    <default name="res_y" value="48"/>
    <path value="include"/>

    <sensor type="perspective">
        <float name="fov" value="39.3"/>
        <string name="fov_axis" value="smaller"/>
        <transform name="to_world">
            <lookat origin="0, 0, 3.9" target="0, 0, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res_x"/>
            <integer name="height" value="$res_y"/>
            <rfilter type="box"/>
        </film>
    </sensor>

    <include filename="room.xml"/>

    <texture type="bitmap" id="domes">
        <string name="filename" value="textures/normals.png"/>
        <boolean name="raw" value="true"/>
    </texture>
    <texture type="bitmap" id="ridges">
        <string name="filename" value="textures/bumps.png"/>
        <boolean name="raw" value="true"/>
        <transform name="to_uv">
            <scale x="2" y="1"/>
        </transform>
    </texture>

    <!-- Domes on a rough-plastic panel against the back wall. -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="0.5" y="0.3"/>
            <translate x="0.3" y="0.55" z="-0.95"/>
        </transform>
        <bsdf type="normalmap">
            <ref name="normalmap" id="domes"/>
            <bsdf type="roughplastic">
                <rgb name="diffuse_reflectance" value="0.2, 0.4, 0.7"/>
                <float name="alpha" value="0.15"/>
            </bsdf>
        </bsdf>
    </shape>
    <!-- A constant tilted normal on a diffuse panel on the left wall. -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="0.3" y="0.3"/>
            <rotate y="1" angle="90"/>
            <translate x="-0.98" y="0.4" z="-0.3"/>
        </transform>
        <bsdf type="normalmap">
            <rgb name="normalmap" value="0.8, 0.35, 0.8"/>
            <bsdf type="diffuse">
                <rgb name="reflectance" value="0.9, 0.9, 0.9"/>
            </bsdf>
        </bsdf>
    </shape>
    <!-- A mirror sphere under the domes. -->
    <shape type="sphere">
        <point name="center" value="-0.55, 0.1, 0.1"/>
        <float name="radius" value="0.2"/>
        <bsdf type="normalmap">
            <texture type="bitmap" name="normalmap">
                <string name="filename" value="textures/normals.png"/>
                <boolean name="raw" value="true"/>
                <transform name="to_uv">
                    <scale x="2" y="1"/>
                </transform>
            </texture>
            <bsdf type="conductor">
                <string name="material" value="none"/>
            </bsdf>
        </bsdf>
    </shape>
    <!-- Ridges on a diffuse sphere. -->
    <shape type="sphere">
        <point name="center" value="0, 0.1, 0.1"/>
        <float name="radius" value="0.2"/>
        <bsdf type="bumpmap">
            <ref id="ridges"/>
            <float name="scale" value="0.05"/>
            <bsdf type="diffuse">
                <rgb name="reflectance" value="0.8, 0.5, 0.2"/>
            </bsdf>
        </bsdf>
    </shape>
    <!-- Ridges on rough copper, deeper. -->
    <shape type="sphere">
        <point name="center" value="0.55, 0.1, 0.1"/>
        <float name="radius" value="0.2"/>
        <bsdf type="bumpmap">
            <ref id="ridges"/>
            <float name="scale" value="0.08"/>
            <bsdf type="roughconductor">
                <string name="material" value="Cu"/>
                <float name="alpha" value="0.1"/>
            </bsdf>
        </bsdf>
    </shape>
    <!-- A cube whose faces carry the ridges, two-sided plastic under the bump map. -->
    <shape type="cube">
        <transform name="to_world">
            <scale value="0.17"/>
            <rotate y="1" angle="30"/>
            <rotate x="1" angle="20"/>
            <translate x="0" y="-0.3" z="0.6"/>
        </transform>
        <bsdf type="bumpmap">
            <texture type="bitmap" name="height">
                <string name="filename" value="textures/bumps.png"/>
                <boolean name="raw" value="true"/>
            </texture>
            <float name="scale" value="0.02"/>
            <bsdf type="twosided">
                <bsdf type="plastic">
                    <rgb name="diffuse_reflectance" value="0.3, 0.7, 0.3"/>
                </bsdf>
            </bsdf>
        </bsdf>
    </shape>

    <integrator type="path">
        <integer name="max_depth" value="6"/>
    </integrator>
</scene>
