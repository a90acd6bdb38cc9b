package spacetow.bench.jmh;

import crappy.dynamics.ContactSettings;
import crappy.dynamics.SleepSettings;
import crappy.world.Preset;
import crappy.world.World;
import crappy.world.WorldConfig;
import crappy.world.WorldState;
import java.util.concurrent.TimeUnit;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Level;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import spacetow.bench.SceneBenchmark;

/**
 * The contact solver's velocity pass, through whole updates (the solver is internal): one update of
 * the bench pyramid ({@code spacetow bench scene pyramid}, 210 boxes) after it has settled for
 * {@link #SETTLE_UPDATES} updates at preset fast, with {@code velocityPasses} velocity passes per
 * iteration and the preset's position passes and timing. Every invocation starts from the same
 * settled state (restored before it, untimed), so the contacts are the same each time; the
 * difference between the scores at 8 and 1 passes, divided by 7 and by the preset's iterations per
 * update (2 at fast), is one velocity pass over the pyramid's contacts.
 */
@State(Scope.Thread)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MICROSECONDS)
public class SolverPassBenchmark {
    static final int SETTLE_UPDATES = 120;

    @Param({"1", "8"})
    public int velocityPasses;

    private World world;
    private WorldState settled;
    private WorldConfig config;

    @Setup(Level.Trial)
    public void settle() {
        WorldConfig fast = SceneBenchmark.config(Preset.FAST, SleepSettings.OFF);
        world = SceneBenchmark.scene("pyramid").build(fast);
        for (int i = 0; i < SETTLE_UPDATES; i++) {
            world.update();
        }
        settled = world.capture();
        ContactSettings contacts = fast.contacts();
        config = fast.withContacts(new ContactSettings(velocityPasses, contacts.positionPasses(), contacts.timing()));
    }

    @Setup(Level.Invocation)
    public void restore() {
        world.restore(settled);
    }

    @Benchmark
    public long update() {
        return world.update(config);
    }
}
