package crappy.simulation;

import crappy.dynamics.ContactSettings;
import crappy.dynamics.ImpulseTiming;
import crappy.dynamics.Integrator;
import crappy.math.Vec2;
import crappy.world.WorldConfig;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Named;

/**
 * The coarse solver settings the impulse-timing scenario tests run at: few iterations per update
 * (1 and 2), deltaT 1/60 s and 0.02 s, RK4 and semi-implicit Euler, 8 velocity and 3 position
 * passes, the settings of the fast presets.
 */
final class CoarseSettings {
    static final double G = 9.81;
    static final int VELOCITY_PASSES = 8;
    static final int POSITION_PASSES = 3;
    static final double[] DELTA_TS = {1.0 / 60.0, 0.02};
    static final Integrator[] INTEGRATORS = {Integrator.RK4, Integrator.SEMI_IMPLICIT_EULER};

    private CoarseSettings() {
    }

    static ContactSettings contacts(ImpulseTiming timing) {
        return new ContactSettings(VELOCITY_PASSES, POSITION_PASSES, timing);
    }

    static WorldConfig config(Integrator integrator, double deltaT, int iterations, int substeps, ImpulseTiming timing) {
        return new WorldConfig(new Vec2(0, -G), deltaT, iterations, substeps, integrator, contacts(timing));
    }

    /** Every combination of integrator, deltaT and {@code iterations}, with one sub-step per iteration. */
    static List<WorldConfig> grid(ImpulseTiming timing, int... iterations) {
        List<WorldConfig> out = new ArrayList<>();
        for (Integrator integrator : INTEGRATORS) {
            for (double deltaT : DELTA_TS) {
                for (int it : iterations) {
                    out.add(config(integrator, deltaT, it, 1, timing));
                }
            }
        }
        return out;
    }

    /** {@code config} as a parameterised test's argument, named by its {@link #label}. */
    static Named<WorldConfig> named(WorldConfig config) {
        return Named.of(label(config), config);
    }

    /** Whether {@code config} is the engine's default rather than one of the coarse settings. */
    static boolean isDefault(WorldConfig config) {
        return config.equals(WorldConfig.DEFAULT);
    }

    static String label(WorldConfig c) {
        return String.format("%s dt=1/%.0f it=%d sub=%d %s", c.integrator(), 1.0 / c.deltaT(), c.iterations(),
                c.substeps(), c.contacts().timing());
    }
}
