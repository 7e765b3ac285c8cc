<?xml version="1.0" encoding="utf-8"?>
<!--
The room every scene in tests/scenes/ includes: scenes/cornell_diffuse.xml without its sensor and integrator
(a Lambertian Cornell box with a ceiling light, a cube and three spheres). Each including scene brings the
sensor, film and filter it tests.
-->
<scene version="3.0.0">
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
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.73, 0.73, 0.73"/>
        </bsdf>
    </shape>
    <!-- Lambertian spheres where cornell_mitsuba.xml has its mirror and glass spheres -->
    <shape type="sphere">
        <point name="center" value="-0.4, -0.75, 0.35"/>
        <float name="radius" value="0.25"/>
        <ref id="white"/>
    </shape>
    <shape type="sphere">
        <point name="center" value="0.4, -0.75, 0.4"/>
        <float name="radius" value="0.25"/>
        <ref id="white"/>
    </shape>

</scene>
