package spacetow.bench;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.dynamics.ContactSettings;
import crappy.dynamics.ImpulseTiming;
import crappy.dynamics.Integrator;
import crappy.dynamics.SleepSettings;
import crappy.world.Preset;
import crappy.world.World;
import crappy.world.WorldConfig;
import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;

/** A study setting carries its contact settings into the world, its label and its reference. */
class SettingTest {
    private static final ContactSettings TUNED = new ContactSettings(8, 3, ImpulseTiming.THIS_ITERATION);

    @Test
    void contactSettingsReachTheWorldConfigWithGravityAndDeltaTKept() {
        Setting s = new Setting(Integrator.RK4, 1, 4, TUNED);
        WorldConfig base = WorldConfig.DEFAULT.withGravity(0.0, -10.0).withDeltaT(1.0 / 60.0);
        WorldConfig config = s.applyTo(base);
        assertEquals(TUNED, config.contacts());
        assertEquals(Integrator.RK4, config.integrator());
        assertEquals(1, config.iterations());
        assertEquals(4, config.substeps());
        assertEquals(base.gravity(), config.gravity());
        assertEquals(Double.doubleToRawLongBits(base.deltaT()), Double.doubleToRawLongBits(config.deltaT()));
        assertEquals(TUNED, new World(config).config().contacts(), "a world built from the setting keeps them");
    }

    @Test
    void threeKnobSettingHasTheDefaultContactSettings() {
        Setting s = new Setting(Integrator.SEMI_IMPLICIT_EULER, 100, 2);
        assertEquals(ContactSettings.DEFAULT, s.contacts());
        assertEquals(ContactSettings.DEFAULT, s.applyTo(WorldConfig.DEFAULT).contacts());
        assertEquals(WorldConfig.DEFAULT, s.applyTo(WorldConfig.DEFAULT), "the engine defaults, contacts included");
    }

    @Test
    void presetSettingTakesThePresetsContactSettings() {
        for (Preset preset : Preset.values()) {
            assertEquals(preset.contacts(), Setting.of(preset).contacts(), preset.label());
            assertEquals(preset.config(), Setting.of(preset).applyTo(WorldConfig.DEFAULT), preset.label());
        }
    }

    @Test
    void labelShowsPassesTimingAndSleeping() {
        assertEquals("rk4/1/1/8/3/this", new Setting(Integrator.RK4, 1, 1, TUNED).label());
        assertEquals("sie/100/2/4/2/next", new Setting(Integrator.SEMI_IMPLICIT_EULER, 100, 2).label());
        assertEquals("rk4/1/4/8/3/this+sleep", new Setting(Integrator.RK4, 1, 4, TUNED).withSleep(SleepSettings.ON).label());
        assertEquals("heun,2,4,8,3,this,off", StudyReport.settingColumns(new Setting(Integrator.IMPROVED_EULER, 2, 4, TUNED)));
        assertEquals("heun,2,4,8,3,this,on",
                StudyReport.settingColumns(new Setting(Integrator.IMPROVED_EULER, 2, 4, TUNED).withSleep(SleepSettings.ON)));
    }

    @Test
    void parseReadsWhatLabelWrites() {
        for (Setting s : new Setting[] {new Setting(Integrator.RK4, 2, 2, TUNED), new Setting(Integrator.SEMI_IMPLICIT_EULER, 100, 2),
                new Setting(Integrator.IMPROVED_EULER, 1, 4, new ContactSettings(1, 0, ImpulseTiming.THIS_ITERATION))}) {
            assertEquals(s, Setting.parse(s.label()), s.label());
        }
        assertEquals(Setting.of(Preset.FAST), Setting.parse(" rk4/2/2/8/3/this "), "surrounding blanks ignored");
    }

    @Test
    void parseRejectsEachMalformedPartNamingItAndWhatItMustBe() {
        assertEquals("setting must be integrator/iterations/substeps/velocity passes/position passes/timing, e.g. "
                + "sie/1/1/4/1/this or soft/1/4/1/3/relax, but was 'rk4/2/2'", rejection("rk4/2/2"));
        assertEquals("setting 'rk5/1/1/4/1/this': integrator must be sie, heun, rk4 or soft but was 'rk5'",
                rejection("rk5/1/1/4/1/this"));
        assertEquals("setting 'sie/x/1/4/1/this': iterations must be an integer from 1 to 10000 but was 'x'",
                rejection("sie/x/1/4/1/this"));
        assertEquals("setting 'sie/1/1/0/1/this': velocity passes must be an integer from 1 to 10000 but was '0'",
                rejection("sie/1/1/0/1/this"));
        assertEquals("setting 'sie/1/1/4/-1/this': position passes must be an integer from 0 to 10000 but was '-1'",
                rejection("sie/1/1/4/-1/this"));
        assertEquals("setting 'sie/1/1/4/1/now': timing must be this or next but was 'now'", rejection("sie/1/1/4/1/now"));
        assertEquals("setting 'soft/1/4/1/3/this': a soft setting ends in relax or norelax but was 'this'",
                rejection("soft/1/4/1/3/this"));
    }

    @Test
    void softStepSettingsAreLabelledSoftAndParsedBack() {
        Setting soft = Setting.parse("soft/1/4/1/3/relax");
        assertTrue(soft.contacts().soft());
        assertEquals(Integrator.SEMI_IMPLICIT_EULER, soft.integrator());
        assertEquals(4, soft.substeps());
        assertEquals(1, soft.contacts().velocityPasses());
        assertEquals("soft/1/4/1/3/relax", soft.label());
        assertEquals("soft,1,4,1,3,relax,off", StudyReport.settingColumns(soft));
        Setting noRelax = Setting.parse("soft/2/8/2/0/norelax");
        assertEquals(false, noRelax.contacts().softStep().relax());
        assertEquals("soft/2/8/2/0/norelax", noRelax.label());
    }

    private static String rejection(String label) {
        return org.junit.jupiter.api.Assertions.assertThrows(IllegalArgumentException.class, () -> Setting.parse(label))
                .getMessage();
    }

    @Test
    void sleepingReachesTheWorldAndTheReference() {
        Setting s = Setting.of(Preset.FAST).withSleep(SleepSettings.ON);
        assertEquals(SleepSettings.ON, s.applyTo(WorldConfig.DEFAULT).sleep());
        assertEquals(SleepSettings.ON, s.refined().sleep());
        assertEquals(SleepSettings.OFF, Setting.of(Preset.FAST).applyTo(WorldConfig.DEFAULT).sleep());
    }

    @Test
    void refinedKeepsContactSettingsAndMultipliesTheResolution() {
        Setting r = new Setting(Integrator.RK4, 2, 1, TUNED).refined();
        assertEquals(new Setting(Integrator.RK4, 16, 8, TUNED), r);
    }

    @Test
    void levelReferenceStaysAtTheDefaultContactSettingsAndLevelsTakeAnyOther() throws IOException {
        LevelScenario level = quickStudy().levels().get(0);
        Setting own = level.ownSetting();
        assertTrue(own.contacts().isDefault(), own.label());
        assertEquals(new Setting(own.integrator(), 8 * own.iterations(), 8 * own.substeps()), own.refined());
        Setting tuned = new Setting(Integrator.RK4, 1, 1, TUNED);
        assertEquals(TUNED, spacetow.level.EngineDefs.worldConfig(level.at(tuned).scene().world()).contacts());
    }

    @Test
    void aLevelTakesTheSettingsSleepingAndItsReferenceSleepsAsItDoes() throws IOException {
        LevelScenario level = quickStudy().levels().get(0);
        Setting sleeping = Setting.of(Preset.FAST).withSleep(SleepSettings.ON);
        assertEquals(SleepSettings.ON, spacetow.level.EngineDefs.worldConfig(level.at(sleeping).scene().world()).sleep());
        assertEquals(SleepSettings.OFF, level.ownSetting().sleep(), "levels ship with sleeping off");
    }

    static AccuracyStudy quickStudy() {
        String root = System.getProperty("spacetow.repo.root");
        Path repo = root == null ? Path.of("..").toAbsolutePath().normalize() : Path.of(root);
        return new AccuracyStudy(true, repo, new PrintWriter(new StringWriter()));
    }
}
