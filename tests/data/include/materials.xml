<scene version="3.0.0">
    <!-- Included by tests/scene_include.rs: a default, a BSDF with an id, and a nested include. -->
    <default name="albedo" value="0.25"/>
    <bsdf type="diffuse" id="grey">
        <rgb name="reflectance" value="$albedo"/>
    </bsdf>
    <include filename="light.xml"/>
</scene>
