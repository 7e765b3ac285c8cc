<?xml version="1.0" encoding="utf-8"?>
<!-- Veach's multiple-importance scene (include/veach_mis.xml) with the direct integrator, one emitter and one BSDF sample: Mitsuba 3's
     docs/scenes/integrator_direct_both.xml. Compared with Mitsuba 3 by scripts/compare-mitsuba (README.md). -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="res_x" value="96"/>
    <default name="res_y" value="64"/>
    <path value="include"/>

    <integrator type="direct">
        <integer name="emitter_samples" value="1"/>
        <integer name="bsdf_samples" value="1"/>
    </integrator>

    <include filename="veach_mis.xml"/>
</scene>
