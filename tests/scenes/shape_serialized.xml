<?xml version="1.0" encoding="utf-8"?>
<!-- Serialized meshes: shape 1 of a file (with normals) and shape 0 (without: vertex normals computed). Compared with Mitsuba 3 by scripts/compare-mitsuba (tests/scenes/README.md). -->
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

    <shape type="serialized">
        <string name="filename" value="meshes/shapes.serialized"/>
        <integer name="shape_index" value="1"/>
        <transform name="to_world"><scale value="0.22"/><translate value="-0.3, 0.2, 0.1"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.3, 0.8"/></bsdf>
    </shape>
    <shape type="serialized">
        <string name="filename" value="meshes/shapes.serialized"/>
        <transform name="to_world"><scale value="0.25"/><rotate y="1" angle="30"/><translate value="0.35, 0.25, 0.0"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.6, 0.2"/></bsdf>
    </shape>

    <integrator type="path">
        <integer name="max_depth" value="6"/>
    </integrator>
</scene>
