package spacetow.bench;

import static org.junit.jupiter.api.Assertions.assertEquals;

import crappy.dynamics.SleepSettings;
import crappy.world.Preset;
import crappy.world.World;
import crappy.world.WorldConfig;
import java.lang.management.ManagementFactory;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/**
 * Once a world's buffers have grown to its scene's size, an update allocates nothing: the second
 * half of every bench scene's run, with sleeping off and on (bodies falling asleep and waking
 * included), counted by the thread allocation counter that {@code bench scene} prints as
 * {@code steady_bytes_per_update}. A behaviour, not a timing: the update loop has no allocation
 * site left in steady state (the count is 0 under {@code -Xint} too), so the figure does not depend
 * on what the compiler removes. One uncounted run first, so the classes are loaded and the
 * compiler has settled; then two counted runs, of which the quieter must be exactly 0: a stage that
 * allocates does so in every run, while a compiler transition (a deoptimisation re-materialising a
 * scalar-replaced object, as in crappy.world.SteadyStateAllocationTest) happens once.
 *
 * <p>Every scene at {@code fast} and at the soft step's {@code soft/1/4/1/3/relax}, and the cave at
 * every preset, as far as test time allows: a
 * {@code balanced} or {@code accurate} pyramid or rain run takes seconds to minutes
 * ({@code bench frontier} prints their {@code balanced} figures, and docs/accuracy.md says how the
 * {@code accurate} ones were measured).
 */
class BenchSceneAllocationTest {
    private static final com.sun.management.ThreadMXBean THREADS =
            (com.sun.management.ThreadMXBean) ManagementFactory.getThreadMXBean();

    @ParameterizedTest(name = "{0} at {1}, sleeping {2}")
    @CsvSource({"cave, fast, false", "cave, fast, true", "pyramid, fast, false", "pyramid, fast, true", "rain, fast, false",
        "rain, fast, true", "cave, default, false", "cave, default, true", "cave, accurate, false", "cave, accurate, true",
        "cave, soft/1/4/1/3/relax, false", "cave, soft/1/4/1/3/relax, true", "pyramid, soft/1/4/1/3/relax, false",
        "pyramid, soft/1/4/1/3/relax, true", "rain, soft/1/4/1/3/relax, false", "rain, soft/1/4/1/3/relax, true"})
    void secondHalfOfARunAllocatesNothing(String name, String preset, boolean sleep) {
        BenchScene scene = SceneBenchmark.scene(name);
        SleepSettings sleeping = sleep ? SleepSettings.ON : SleepSettings.OFF;
        // a preset by name, or any study setting by its label (the soft step's Box2D-like operating point)
        WorldConfig config = preset.contains("/") ? SceneBenchmark.config(preset, sleeping)
                : SceneBenchmark.config(Preset.named(preset), sleeping);
        run(scene, config);
        long first = run(scene, config);
        long second = run(scene, config);
        assertEquals(0L, Math.min(first, second),
                name + " at " + preset + " allocated in the second half of both runs (bytes): " + first + ", " + second);
    }

    /** Runs a fresh world of {@code scene} with {@code config}; the bytes allocated over its second half. */
    private static long run(BenchScene scene, WorldConfig config) {
        World world = scene.build(config);
        int half = scene.updates() / 2;
        for (int i = 0; i < half; i++) {
            world.update();
        }
        long thread = Thread.currentThread().getId();
        long before = THREADS.getThreadAllocatedBytes(thread);
        for (int i = half; i < scene.updates(); i++) {
            world.update();
        }
        return THREADS.getThreadAllocatedBytes(thread) - before;
    }
}
