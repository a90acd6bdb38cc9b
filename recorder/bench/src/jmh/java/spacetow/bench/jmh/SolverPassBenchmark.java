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
 * {@link #SETTLE_UPDATES} updates at {@code setting} (preset {@code fast}, or the soft step at
 * {@code soft/1/4/1/3/relax}), with {@code velocityPasses} velocity passes per iteration (per
 * sub-step for the soft step) and the setting's other knobs. Every invocation starts from the same
 * settled state (restored before it, untimed), so the contacts are the same each time; the
 * difference between the scores at 8 and 1 passes, divided by 7 and by the velocity solves per
 * update (fast's 2 iterations; the soft step's 4 sub-steps), is one velocity pass over the
 * pyramid's contacts.
 */
@State(Scope.Thread)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MICROSECONDS)
public class SolverPassBenchmark {
    static final int SETTLE_UPDATES = 120;

    @Param({"fast", "soft/1/4/1/3/relax"})
    public String setting;

    @Param({"1", "8"})
    public int velocityPasses;

    private World world;
    private WorldState settled;
    private WorldConfig config;

    @Setup(Level.Trial)
    public void settle() {
        WorldConfig base = setting.equals("fast") ? SceneBenchmark.config(Preset.FAST, SleepSettings.OFF)
                : SceneBenchmark.config(setting, SleepSettings.OFF);
        world = SceneBenchmark.scene("pyramid").build(base);
        for (int i = 0; i < SETTLE_UPDATES; i++) {
            world.update(base);
        }
        settled = world.capture();
        ContactSettings contacts = base.contacts();
        config = base.withContacts(contacts.withVelocityPasses(velocityPasses));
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
