package crappy.simulation;

import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.dynamics.Body;
import crappy.dynamics.BodyDef;
import crappy.geometry.PolygonShape;
import crappy.world.Preset;
import crappy.world.World;
import crappy.world.WorldConfig;
import org.junit.jupiter.api.Test;

/**
 * Mass ratio: a unit box of density 1000 resting on a unit box of density 1 on a static ground,
 * placed touching, at the default preset (deltaT 0.02 s, gravity (0, -9.81)), for 10 s.
 *
 * <p>The answer is that nothing moves. Asked for: overlap ≤ 1 cm (top into bottom and bottom
 * into the ground, 20 slops: the solver tolerates 0.5 mm and corrects the rest gradually; sinking
 * is the overlaps) and drift ≤ 1 cm (the largest distance either centre moves sideways). Symmetric support keeps sideways forces at zero, so any slide is
 * the solver's: the rounding of sequential passes over a contact whose two sides differ 1000-fold.
 * The break points at larger ratios, per preset, are printed by {@code spacetow bench extremes --only=mass}.
 */
class HeavyOnLightStackTest {
    /** {top overlap, bottom overlap, drift}: maxima over {@code updates} updates at {@code config}. */
    static double[] stack(WorldConfig config, double ratio, int updates) {
        World world = new World(config);
        world.addBody(BodyDef.staticBody(PolygonShape.box(5, 0.5)).withPosition(0, -0.5));
        Body light = world.addBody(BodyDef.dynamic(PolygonShape.box(0.5, 0.5)).withPosition(0, 0.5));
        Body heavy = world.addBody(BodyDef.dynamic(PolygonShape.box(0.5, 0.5)).withPosition(0, 1.5)
                .withDensity(ratio));
        double top = 0;
        double bottom = 0;
        double drift = 0;
        for (int u = 0; u < updates; u++) {
            world.update();
            top = Math.max(top, (light.centerOfMass().y() + 0.5) - (heavy.centerOfMass().y() - 0.5));
            bottom = Math.max(bottom, -(light.centerOfMass().y() - 0.5));
            drift = Math.max(drift, Math.max(Math.abs(light.centerOfMass().x()), Math.abs(heavy.centerOfMass().x())));
        }
        return new double[] {top, bottom, drift};
    }

    @Test
    void thousandToOneStackHoldsTenSecondsAtTheDefaultPreset() {
        double[] r = stack(Preset.DEFAULT.config(), 1000, 500);
        System.out.printf("1:1000 stack, default preset, 10 s: overlap %.3e / %.3e m, drift %.3e m%n", r[0], r[1], r[2]);
        assertTrue(r[0] <= 0.01 && r[1] <= 0.01, "overlap " + r[0] + " / " + r[1]);
        assertTrue(r[2] <= 0.01, "drift " + r[2]);
    }
}
