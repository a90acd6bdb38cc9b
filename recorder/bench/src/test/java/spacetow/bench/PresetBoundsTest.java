package spacetow.bench;

import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.world.Preset;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;

/**
 * Each preset is what the study says it is: its errors on two reference scenes (the undamped
 * spring's position error in metres, the bouncing ball's relative bounce-height error) are within
 * the bounds docs/accuracy.md documents for it. The runs are deterministic, so the measured values are exactly the study's; each bound is
 * the study's figure rounded up to the next 1, 2 or 5 in its decade, so a change to the engine
 * that makes a preset worse than documented fails here.
 */
class PresetBoundsTest {
    /** Documented bounds (docs/accuracy.md, "Presets"): spring, bounce. */
    static double[] bounds(Preset preset) {
        return switch (preset) {
            case FAST -> new double[] {2e-6, 5e-2};
            case DEFAULT -> new double[] {5e-8, 1e-4};
            case ACCURATE -> new double[] {1e-10, 5e-4};
        };
    }

    @ParameterizedTest
    @EnumSource(Preset.class)
    void presetErrorsAreWithinTheirDocumentedBounds(Preset preset) {
        double[] bound = bounds(preset);
        Outcome spring = run(SpringScene.undamped(), preset);
        Outcome bounce = run(new BounceScene(), preset);
        System.out.printf("%s: spring %.4g m (bound %.0g), bounce %.4g (bound %.0g)%n", preset.label(),
                spring.error(), bound[0], bounce.error(), bound[1]);
        assertTrue(spring.stable() && spring.error() <= bound[0],
                preset.label() + " spring error " + spring.error() + " exceeds " + bound[0]);
        assertTrue(bounce.stable() && bounce.error() <= bound[1],
                preset.label() + " bounce error " + bounce.error() + " exceeds " + bound[1]);
    }

    private static Outcome run(Scenario scene, Preset preset) {
        Trial trial = scene.start(Setting.of(preset));
        while (trial.step()) {
            // run to the end
        }
        return trial.outcome();
    }
}
