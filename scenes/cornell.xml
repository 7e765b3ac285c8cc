<?xml version="1.0" encoding="utf-8"?>
<!--
The report's Cornell box (figures 2-4): red left wall, green right wall, an area light below the ceiling,
a Lambertian cube mesh, an Oren-Nayar sphere (roughdiffuse, alpha 1), a mirror sphere and a glass sphere
(index 1.6). Override with -D spp=.. -D res_x=.. -D res_y=.. -D integrator=path|fiveterm.
Units: the box spans [-1, 1]^3, floor at y = -1, open front at z = +1; the camera looks along -z.
-->
<scene version="3.0.0">
    <default name="sampler" value="multijitter"/>
    <default name="spp" value="400"/>
    <default name="res_x" value="256"/>
    <default name="res_y" value="192"/>
    <default name="integrator" value="fiveterm"/>

    <sensor type="perspective">
        <float name="fov" value="39.3"/>
        <string name="fov_axis" value="smaller"/>
        <transform name="to_world">
            <lookat origin="0, 0, 3.9" target="0, 0, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="$sampler">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res_x"/>
            <integer name="height" value="$res_y"/>
            <rfilter type="box"/>
        </film>
    </sensor>

    <bsdf type="diffuse" id="white">
        <rgb name="reflectance" value="0.73, 0.73, 0.73"/>
    </bsdf>
    <bsdf type="diffuse" id="red">
        <rgb name="reflectance" value="0.63, 0.065, 0.05"/>
    </bsdf>
    <bsdf type="diffuse" id="green">
        <rgb name="reflectance" value="0.14, 0.45, 0.091"/>
    </bsdf>

    <!-- floor (y = -1, facing up) -->
    <shape type="rectangle">
        <transform name="to_world">
            <rotate x="1" angle="-90"/>
            <translate y="-1"/>
        </transform>
        <ref id="white"/>
    </shape>
    <!-- ceiling (y = 1, facing down) -->
    <shape type="rectangle">
        <transform name="to_world">
            <rotate x="1" angle="90"/>
            <translate y="1"/>
        </transform>
        <ref id="white"/>
    </shape>
    <!-- back wall (z = -1, facing the camera) -->
    <shape type="rectangle">
        <transform name="to_world">
            <translate z="-1"/>
        </transform>
        <ref id="white"/>
    </shape>
    <!-- left wall (x = -1, red, facing +x) -->
    <shape type="rectangle">
        <transform name="to_world">
            <rotate y="1" angle="90"/>
            <translate x="-1"/>
        </transform>
        <ref id="red"/>
    </shape>
    <!-- right wall (x = 1, green, facing -x) -->
    <shape type="rectangle">
        <transform name="to_world">
            <rotate y="1" angle="-90"/>
            <translate x="1"/>
        </transform>
        <ref id="green"/>
    </shape>
    <!-- area light: a 0.5 x 0.5 square just below the ceiling, facing down -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.25"/>
            <rotate x="1" angle="90"/>
            <translate y="0.99"/>
        </transform>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0, 0, 0"/>
        </bsdf>
        <emitter type="area">
            <rgb name="radiance" value="17, 12, 4"/>
        </emitter>
    </shape>

    <!-- Lambertian cube, rotated, back left -->
    <shape type="cube">
        <transform name="to_world">
            <scale value="0.3"/>
            <rotate y="1" angle="25"/>
            <translate value="-0.45, -0.7, -0.35"/>
        </transform>
        <ref id="white"/>
    </shape>
    <!-- Oren-Nayar sphere, back right -->
    <shape type="sphere">
        <point name="center" value="0.45, -0.7, -0.4"/>
        <float name="radius" value="0.3"/>
        <bsdf type="roughdiffuse">
            <rgb name="reflectance" value="0.73, 0.73, 0.73"/>
            <float name="alpha" value="1"/>
        </bsdf>
    </shape>
    <!-- mirror sphere, front left -->
    <shape type="sphere">
        <point name="center" value="-0.4, -0.75, 0.35"/>
        <float name="radius" value="0.25"/>
        <bsdf type="conductor">
            <string name="material" value="none"/>
        </bsdf>
    </shape>
    <!-- glass sphere of index 1.6, front right -->
    <shape type="sphere">
        <point name="center" value="0.4, -0.75, 0.4"/>
        <float name="radius" value="0.25"/>
        <bsdf type="dielectric">
            <float name="int_ior" value="1.6"/>
            <string name="ext_ior" value="air"/>
            <!-- Our extension: the report's Schlick approximation (Mitsuba's dielectric is exact). -->
            <string name="fresnel" value="schlick"/>
        </bsdf>
    </shape>

    <integrator type="$integrator"/>
</scene>
