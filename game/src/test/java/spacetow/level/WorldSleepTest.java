package spacetow.level;

import static org.junit.jupiter.api.Assertions.assertEquals;

import crappy.dynamics.ContactSettings;
import crappy.dynamics.ImpulseTiming;
import crappy.dynamics.Integrator;
import crappy.dynamics.SleepSettings;
import crappy.math.Vec2;
import crappy.world.Preset;
import crappy.world.WorldConfig;
import org.junit.jupiter.api.Test;

/** The world's optional {@code sleep} object: read from files, carried to the engine and back. */
class WorldSleepTest {
    private static SceneDef scene(String world) {
        return SceneFiles.parseScene("s.json", """
                { "format": "crappy-scene", "version": 1, "name": "s", "world": %s }
                """.formatted(world));
    }

    @Test
    void aWorldWithoutASleepObjectDoesNotSleep() {
        assertEquals(SleepSettings.OFF, scene("{ \"iterations\": 5 }").world().sleep());
        assertEquals(SleepSettings.OFF, WorldDef.DEFAULT.sleep());
        assertEquals(SleepSettings.OFF, EngineDefs.worldConfig(WorldDef.DEFAULT).sleep());
    }

    @Test
    void anEmptySleepObjectTurnsSleepingOnWithTheEngineTolerances() {
        assertEquals(SleepSettings.ON, scene("{ \"sleep\": {} }").world().sleep());
    }

    @Test
    void everySleepFieldIsReadAndReachesTheEngine() {
        WorldDef world = scene("""
                { "sleep": { "enabled": true, "linearTolerance": 0.05, "angularTolerance": 0.1, "timeToSleep": 2 } }
                """).world();
        SleepSettings expected = new SleepSettings(true, 0.05, 0.1, 2.0);
        assertEquals(expected, world.sleep());
        assertEquals(expected, EngineDefs.worldConfig(world).sleep());
    }

    @Test
    void anAbsentSleepFieldKeepsItsDefaultAndEnabledFalseKeepsTheTolerances() {
        assertEquals(new SleepSettings(true, SleepSettings.DEFAULT_LINEAR_TOLERANCE, SleepSettings.DEFAULT_ANGULAR_TOLERANCE,
                1.5), scene("{ \"sleep\": { \"timeToSleep\": 1.5 } }").world().sleep());
        assertEquals(new SleepSettings(false, 0.0, SleepSettings.DEFAULT_ANGULAR_TOLERANCE,
                SleepSettings.DEFAULT_TIME_TO_SLEEP),
                scene("{ \"sleep\": { \"enabled\": false, \"linearTolerance\": 0 } }").world().sleep());
        assertEquals(SleepSettings.OFF, scene("{ \"sleep\": { \"enabled\": false } }").world().sleep());
    }

    @Test
    void anEngineConfigurationSurvivesTheFileFormInFull() {
        WorldConfig config = new WorldConfig(new Vec2(0.0, -0.95), 0.01, 3, 4, Integrator.RK4,
                new ContactSettings(8, 3, ImpulseTiming.THIS_ITERATION), new SleepSettings(true, 0.02, 0.03, 0.25));
        assertEquals(config, EngineDefs.worldConfig(WorldDef.of(config)));
    }

    @Test
    void solverContactAndPresetChangesKeepTheSleepSettings() {
        SleepSettings custom = new SleepSettings(true, 0.02, 0.03, 0.25);
        WorldDef world = WorldDef.DEFAULT.withSleep(custom);
        assertEquals(custom, world.withSolver(Integrator.RK4, 7, 1).sleep());
        assertEquals(custom, world.withContacts(new ContactSettings(6, 1, ImpulseTiming.THIS_ITERATION)).sleep());
        for (Preset preset : Preset.values()) {
            WorldDef chosen = world.withPreset(preset);
            assertEquals(custom, chosen.sleep(), preset.label());
            assertEquals(preset.applyTo(EngineDefs.worldConfig(world)), EngineDefs.worldConfig(chosen), preset.label());
        }
    }
}
