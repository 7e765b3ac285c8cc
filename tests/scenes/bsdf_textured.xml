<?xml version="1.0" encoding="utf-8"?>
<!-- Textured BSDF parameters and the tangent frame: a bitmap on a rectangle (sRGB decoding, its orientation) and on plastic, checkerboards as a diffuse reflectance (with to_uv), a blendbsdf weight, a mask opacity and a rough conductor's alpha, an anisotropic conductor on a sphere, whose alpha_u follows Mitsuba's dp_du, and a rough conductor whose eta and k are textures. Compared with Mitsuba 3 by scripts/compare-mitsuba (tests/scenes/README.md). -->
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

    <texture type="checkerboard" id="checks">
        <rgb name="color0" value="0.8, 0.7, 0.2"/>
        <rgb name="color1" value="0.1, 0.2, 0.6"/>
        <transform name="to_uv">
            <scale x="6" y="3"/>
        </transform>
    </texture>

    <!-- The bitmap on a panel against the back wall, upright. -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="0.5" y="0.25"/>
            <translate x="0.3" y="0.6" z="-0.95"/>
        </transform>
        <bsdf type="diffuse">
            <texture type="bitmap" name="reflectance">
                <string name="filename" value="textures/grid.png"/>
                <string name="filter_type" value="nearest"/>
            </texture>
        </bsdf>
    </shape>
    <!-- A checkerboard sphere. -->
    <shape type="sphere">
        <point name="center" value="-0.55, 0.1, 0.1"/>
        <float name="radius" value="0.2"/>
        <bsdf type="diffuse">
            <ref name="reflectance" id="checks"/>
        </bsdf>
    </shape>
    <!-- Plastic over the bitmap, bilinear and mirrored. -->
    <shape type="sphere">
        <point name="center" value="0, 0.1, 0.1"/>
        <float name="radius" value="0.2"/>
        <bsdf type="plastic">
            <texture type="bitmap" name="diffuse_reflectance">
                <string name="filename" value="textures/grid.png"/>
                <string name="wrap_mode" value="mirror"/>
                <transform name="to_uv">
                    <scale x="2" y="2"/>
                </transform>
            </texture>
        </bsdf>
    </shape>
    <!-- A blend of red diffuse and a mirror, weighted by a checkerboard. -->
    <shape type="sphere">
        <point name="center" value="0.55, 0.1, 0.1"/>
        <float name="radius" value="0.2"/>
        <bsdf type="blendbsdf">
            <texture type="checkerboard" name="weight">
                <float name="color0" value="0.1"/>
                <float name="color1" value="0.9"/>
                <transform name="to_uv">
                    <scale x="4" y="4"/>
                </transform>
            </texture>
            <bsdf type="diffuse">
                <rgb name="reflectance" value="0.8, 0.15, 0.1"/>
            </bsdf>
            <bsdf type="conductor"/>
        </bsdf>
    </shape>
    <!-- A cut-out: a mask whose opacity is a checkerboard. -->
    <shape type="sphere">
        <point name="center" value="-0.5, -0.3, 0.6"/>
        <float name="radius" value="0.17"/>
        <bsdf type="mask">
            <texture type="checkerboard" name="opacity">
                <float name="color0" value="1"/>
                <float name="color1" value="0"/>
                <transform name="to_uv">
                    <scale x="8" y="4"/>
                </transform>
            </texture>
            <bsdf type="twosided">
                <bsdf type="diffuse">
                    <rgb name="reflectance" value="0.2, 0.7, 0.3"/>
                </bsdf>
            </bsdf>
        </bsdf>
    </shape>
    <!-- Rough gold with a checkerboard roughness. -->
    <shape type="sphere">
        <point name="center" value="0, -0.3, 0.6"/>
        <float name="radius" value="0.17"/>
        <bsdf type="roughconductor">
            <string name="material" value="Au"/>
            <string name="distribution" value="ggx"/>
            <texture type="checkerboard" name="alpha">
                <float name="color0" value="0.05"/>
                <float name="color1" value="0.4"/>
                <transform name="to_uv">
                    <scale x="4" y="2"/>
                </transform>
            </texture>
        </bsdf>
    </shape>
    <!-- Brushed aluminium: anisotropic, along dp_du (around the sphere's axis). -->
    <shape type="sphere">
        <point name="center" value="0.5, -0.3, 0.6"/>
        <float name="radius" value="0.17"/>
        <bsdf type="roughconductor">
            <string name="material" value="Al"/>
            <float name="alpha_u" value="0.03"/>
            <float name="alpha_v" value="0.4"/>
        </bsdf>
    </shape>

    <!-- A metal panel on the right wall whose eta and k are checkerboards (Mitsuba's checkerboard holds
         colours in [0, 1] only, so these are no real metal's). -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="0.35" y="0.3"/>
            <rotate y="1" angle="-90"/>
            <translate x="0.98" y="0.35" z="-0.2"/>
        </transform>
        <bsdf type="roughconductor">
            <float name="alpha" value="0.2"/>
            <texture type="checkerboard" name="eta">
                <rgb name="color0" value="0.143, 0.375, 0.9"/>
                <rgb name="color1" value="0.5, 0.4, 0.3"/>
                <transform name="to_uv">
                    <scale x="3" y="3"/>
                </transform>
            </texture>
            <texture type="checkerboard" name="k">
                <rgb name="color0" value="1.0, 0.95, 0.9"/>
                <rgb name="color1" value="0.7, 0.8, 1.0"/>
                <transform name="to_uv">
                    <scale x="3" y="3"/>
                </transform>
            </texture>
        </bsdf>
    </shape>

    <integrator type="path">
        <integer name="max_depth" value="6"/>
    </integrator>
</scene>
