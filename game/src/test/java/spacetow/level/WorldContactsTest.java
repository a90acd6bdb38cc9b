package spacetow.level;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.dynamics.ContactSettings;
import crappy.dynamics.ImpulseTiming;
import crappy.dynamics.Integrator;
import crappy.dynamics.SoftStep;
import crappy.math.Vec2;
import crappy.world.Preset;
import crappy.world.WorldConfig;
import org.junit.jupiter.api.Test;

/** The world's optional {@code contacts} object: read from files, carried to the engine and back. */
class WorldContactsTest {
    private static SceneDef scene(String world) {
        return SceneFiles.parseScene("s.json", """
                { "format": "crappy-scene", "version": 1, "name": "s", "world": %s }
                """.formatted(world));
    }

    @Test
    void aWorldWithoutContactsHasTheDefaultSettings() {
        assertEquals(ContactSettings.DEFAULT, scene("{ \"iterations\": 5 }").world().contacts());
        assertEquals(ContactSettings.DEFAULT, scene("{ \"contacts\": {} }").world().contacts());
        assertEquals(ContactSettings.DEFAULT, WorldDef.DEFAULT.contacts());
    }

    @Test
    void everyContactFieldIsReadAndReachesTheEngine() {
        WorldDef world = scene("""
                { "contacts": { "velocityPasses": 8, "positionPasses": 3, "impulseTiming": "thisIteration" } }
                """).world();
        ContactSettings expected = new ContactSettings(8, 3, ImpulseTiming.THIS_ITERATION);
        assertEquals(expected, world.contacts());
        assertEquals(expected, EngineDefs.worldConfig(world).contacts());
    }

    @Test
    void theSoftStepFieldsAreReadAndReachTheEngine() {
        WorldDef world = scene("""
                { "contacts": { "velocityPasses": 1, "softStep": true, "contactHertz": 20, "contactDampingRatio": 2.5,
                                "pushOutSpeed": 1.5, "relax": false } }
                """).world();
        ContactSettings expected = new ContactSettings(1, 2, ImpulseTiming.NEXT_ITERATION,
                new SoftStep(true, 20.0, 2.5, 1.5, false));
        assertEquals(expected, world.contacts());
        assertEquals(expected, EngineDefs.worldConfig(world).contacts());
        assertEquals(ContactSettings.DEFAULT.withSoftStep(SoftStep.ON),
                scene("{ \"contacts\": { \"softStep\": true } }").world().contacts());
    }

    @Test
    void anAbsentContactFieldKeepsItsDefault() {
        assertEquals(new ContactSettings(4, 0, ImpulseTiming.NEXT_ITERATION),
                scene("{ \"contacts\": { \"positionPasses\": 0 } }").world().contacts());
        assertEquals(new ContactSettings(4, 2, ImpulseTiming.THIS_ITERATION),
                scene("{ \"contacts\": { \"impulseTiming\": \"thisIteration\" } }").world().contacts());
    }

    @Test
    void anEngineConfigurationSurvivesTheFileFormInFull() {
        WorldConfig config = new WorldConfig(new Vec2(0.0, -0.95), 0.01, 3, 4, Integrator.RK4,
                new ContactSettings(8, 3, ImpulseTiming.THIS_ITERATION));
        assertEquals(config, EngineDefs.worldConfig(WorldDef.of(config)));
    }

    @Test
    void solverAndPresetChangesKeepOrSetTheContactSettings() {
        ContactSettings custom = new ContactSettings(6, 1, ImpulseTiming.THIS_ITERATION);
        WorldDef world = WorldDef.DEFAULT.withContacts(custom);
        assertEquals(custom, world.withSolver(Integrator.RK4, 7, 1).contacts());
        for (Preset preset : Preset.values()) {
            WorldDef chosen = world.withPreset(preset);
            assertEquals(preset.contacts(), chosen.contacts(), preset.label());
            assertEquals(preset.applyTo(EngineDefs.worldConfig(world)), EngineDefs.worldConfig(chosen), preset.label());
        }
    }

    @Test
    void enumeratedNamesAreKebabCaseAndEarlierSpellingsStillRead() {
        assertEquals("next-iteration", WorldDef.timingName(ImpulseTiming.NEXT_ITERATION));
        assertEquals("this-iteration", WorldDef.timingName(ImpulseTiming.THIS_ITERATION));
        assertEquals("semi-implicit-euler", WorldDef.integratorName(Integrator.SEMI_IMPLICIT_EULER));
        for (String spelling : new String[] {"this-iteration", "This-Iteration", "thisIteration", "THIS_ITERATION"}) {
            assertEquals(ImpulseTiming.THIS_ITERATION, EngineDefs.timing(spelling), spelling);
        }
        assertEquals(Integrator.IMPROVED_EULER, EngineDefs.integrator("improvedEuler"));
        assertTrue(EnumNames.isOldSpelling(Integrator.IMPROVED_EULER, "improvedEuler"));
        assertFalse(EnumNames.isOldSpelling(Integrator.IMPROVED_EULER, "Improved-Euler"));
        assertEquals(new ContactSettings(4, 2, ImpulseTiming.THIS_ITERATION),
                scene("{ \"contacts\": { \"impulseTiming\": \"this-iteration\" } }").world().contacts());
    }
}
