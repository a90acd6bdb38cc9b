package spacetow.bench;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.dynamics.ContactSettings;
import crappy.dynamics.ImpulseTiming;
import crappy.dynamics.Integrator;
import crappy.dynamics.SleepSettings;
import crappy.world.Preset;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Path;
import java.util.HashSet;
import java.util.List;
import org.junit.jupiter.api.Test;

/** The study's grid: the default-contacts grid kept, same-iteration points and pass-count variations added. */
class StudyGridTest {
    private static final ContactSettings TUNED = new ContactSettings(8, 3, ImpulseTiming.THIS_ITERATION);

    private static List<Setting> grid(boolean quick) {
        return new AccuracyStudy(quick, Path.of("."), new PrintWriter(new StringWriter())).settings();
    }

    @Test
    void fullGridKeepsTheDefaultContactsGrid() {
        List<Setting> grid = grid(false);
        for (Integrator integrator : Integrator.values()) {
            for (int iterations : new int[] {1, 2, 5, 10, 25, 50, 100, 200}) {
                for (int substeps : new int[] {1, 2, 4}) {
                    Setting s = new Setting(integrator, iterations, substeps);
                    assertTrue(grid.contains(s), s.label());
                }
            }
        }
    }

    @Test
    void fullGridHasTheSameIterationGridForEveryIntegrator() {
        List<Setting> grid = grid(false);
        for (Integrator integrator : Integrator.values()) {
            for (int iterations : new int[] {1, 2, 5, 10, 25}) {
                for (int substeps : new int[] {1, 2, 4}) {
                    Setting s = new Setting(integrator, iterations, substeps, TUNED);
                    assertTrue(grid.contains(s), s.label());
                }
            }
        }
    }

    @Test
    void fullGridVariesPassCountsAtOneRk4IterationUnderBothTimings() {
        List<Setting> grid = grid(false);
        for (ImpulseTiming timing : ImpulseTiming.values()) {
            for (int substeps : new int[] {1, 4}) {
                for (int velocity : new int[] {4, 8, 12}) {
                    for (int position : new int[] {2, 3, 6}) {
                        Setting s = new Setting(Integrator.RK4, 1, substeps, new ContactSettings(velocity, position, timing));
                        assertTrue(grid.contains(s), s.label());
                    }
                }
            }
        }
    }

    @Test
    void fullGridSizeAndNoDuplicates() {
        List<Setting> grid = grid(false);
        assertEquals(grid.size(), new HashSet<>(grid).size());
        // 72 at the default contacts (engine defaults among them), 60 same-iteration,
        // 2 timings × 3 sub-step counts × 12 pass variations less the 5 already on the two grids
        // (4/2/next at 1 and 4 sub-steps, 8/3/this at 1, 3 and 4), the soft step's 3 sub-step counts
        // × 2 pass counts, and the three presets with sleeping
        assertEquals(72 + 60 + 67 + 6 + 3, grid.size());
        // the default-contacts grid and rk4/1/3/4/2/next from the pass variations; the presets with
        // sleeping have same-iteration impulses
        assertEquals(73, grid.stream().filter(s -> s.contacts().isDefault()).count());
        for (Preset preset : Preset.values()) {
            assertTrue(grid.contains(Setting.of(preset).withSleep(SleepSettings.ON)), preset.label());
        }
        assertEquals(3, grid.stream().filter(s -> s.sleep().enabled()).count());
    }

    @Test
    void theSoftStepPartRunsEverySubStepCountAgainstThePassCounts() {
        List<Setting> grid = grid(false);
        for (String label : new String[] {"soft/1/2/1/3/relax", "soft/1/4/1/3/relax", "soft/1/8/1/3/relax",
                "soft/1/2/2/3/relax", "soft/1/4/2/3/relax", "soft/1/8/2/3/relax"}) {
            assertTrue(grid.contains(Setting.parse(label)), label);
        }
        assertEquals(6, grid.stream().filter(s -> s.contacts().soft()).count());
        assertTrue(grid(true).contains(Setting.parse("soft/1/4/1/3/relax")), "the quick grid has one soft point");
    }

    @Test
    void quickGridHasASameIterationPoint() {
        List<Setting> grid = grid(true);
        assertTrue(grid.stream().anyMatch(s -> s.contacts().timing() == ImpulseTiming.THIS_ITERATION), grid.toString());
        assertTrue(grid.contains(new Setting(Integrator.RK4, 1, 1, TUNED)));
    }
}
