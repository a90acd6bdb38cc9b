package spacetow.bench.extremes;

import static org.junit.jupiter.api.Assertions.assertEquals;

import crappy.dynamics.ContactSettings;
import crappy.dynamics.ImpulseTiming;
import crappy.world.WorldConfig;
import org.junit.jupiter.api.Test;

class ExtremesDescribeTest {
    @Test
    void aRowNamesContactSettingsOnlyWhenTheyAreNotTheDefaults() {
        assertEquals("deltaT 0.0200, 100 iterations × 2 sub-steps", ExtremesReport.describe(WorldConfig.DEFAULT));
        WorldConfig custom = WorldConfig.DEFAULT.withContacts(new ContactSettings(8, 3, ImpulseTiming.THIS_ITERATION));
        assertEquals("deltaT 0.0200, 100 iterations × 2 sub-steps, contacts 8 velocity + 3 position passes,"
                + " impulses THIS_ITERATION", ExtremesReport.describe(custom));
    }
}
