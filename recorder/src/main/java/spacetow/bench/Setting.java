package spacetow.bench;

import crappy.dynamics.Integrator;
import crappy.world.Preset;
import crappy.world.WorldConfig;
import java.util.Locale;

/** One point of the study's grid: the solver knobs a world runs with; gravity and deltaT stay the scene's. */
record Setting(Integrator integrator, int iterations, int substeps) {
    static Setting of(Preset preset) {
        return new Setting(preset.integrator(), preset.iterations(), preset.substeps());
    }

    WorldConfig applyTo(WorldConfig base) {
        return new WorldConfig(base.gravity(), base.deltaT(), iterations, substeps, integrator);
    }

    /** Eight times the iterations and the sub-steps: the high-resolution reference for levels. */
    Setting refined() {
        return new Setting(integrator, 8 * iterations, 8 * substeps);
    }

    /** Short name of the integrator for tables: {@code sie}, {@code heun}, {@code rk4}. */
    String integratorLabel() {
        return switch (integrator) {
            case SEMI_IMPLICIT_EULER -> "sie";
            case IMPROVED_EULER -> "heun";
            case RK4 -> "rk4";
        };
    }

    String label() {
        return String.format(Locale.ROOT, "%s/%d/%d", integratorLabel(), iterations, substeps);
    }
}
