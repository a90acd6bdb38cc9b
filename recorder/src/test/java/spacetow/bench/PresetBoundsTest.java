package spacetow.bench;

import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.world.Preset;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;

/**
 * Each preset is what the study says it is: its errors on two reference scenes (projectile and
 * undamped spring, position error in metres) are within the bounds docs/accuracy.md documents for
 * it. The runs are deterministic, so the measured values are exactly the study's; each bound is
 * the study's figure rounded up to the next 1, 2 or 5 in its decade, so a change to the engine
 * that makes a preset worse than documented fails here.
 */
class PresetBoundsTest {
    /** Documented bounds (docs/accuracy.md, "Presets"): projectile, spring. */
    static double[] bounds(Preset preset) {
        return switch (preset) {
            case FAST -> new double[] {BOUND_FAST_PROJECTILE, BOUND_FAST_SPRING};
            case DEFAULT -> new double[] {BOUND_DEFAULT_PROJECTILE, BOUND_DEFAULT_SPRING};
            case ACCURATE -> new double[] {BOUND_ACCURATE_PROJECTILE, BOUND_ACCURATE_SPRING};
        };
    }

    static final double BOUND_FAST_PROJECTILE = 0;
    static final double BOUND_FAST_SPRING = 0;
    static final double BOUND_DEFAULT_PROJECTILE = 0;
    static final double BOUND_DEFAULT_SPRING = 0;
    static final double BOUND_ACCURATE_PROJECTILE = 0;
    static final double BOUND_ACCURATE_SPRING = 0;

    @ParameterizedTest
    @EnumSource(Preset.class)
    void presetErrorsAreWithinTheirDocumentedBounds(Preset preset) {
        double[] bound = bounds(preset);
        Outcome projectile = run(BallisticScene.projectile(), preset);
        Outcome spring = run(SpringScene.undamped(), preset);
        System.out.printf("%s: projectile %.4g m (bound %.1g), spring %.4g m (bound %.1g)%n", preset.label(),
                projectile.error(), bound[0], spring.error(), bound[1]);
        assertTrue(projectile.stable() && projectile.error() <= bound[0],
                preset.label() + " projectile error " + projectile.error() + " exceeds " + bound[0]);
        assertTrue(spring.stable() && spring.error() <= bound[1],
                preset.label() + " spring error " + spring.error() + " exceeds " + bound[1]);
    }

    private static Outcome run(Scenario scene, Preset preset) {
        Trial trial = scene.start(Setting.of(preset));
        while (trial.step()) {
            // run to the end
        }
        return trial.outcome();
    }
}
