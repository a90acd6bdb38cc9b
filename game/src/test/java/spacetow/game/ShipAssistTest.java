package spacetow.game;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import spacetow.input.Control;
import spacetow.input.FormatException;
import spacetow.input.InputFrame;
import spacetow.level.EngineDefs;
import spacetow.level.LevelDef;
import spacetow.level.SceneFiles;
import org.junit.jupiter.api.Test;

/** The optional flight assist: the ship's spin decays by (1 - c·deltaT) per update once the keys are let go. */
class ShipAssistTest {
    private static final double RATE = 3.0;

    private static LevelDef withDamping(LevelDef l, double rate) {
        return new LevelDef(l.id(), l.title(), l.scene(), l.walls(), l.ship(), l.payload(), l.finishStart(),
                l.finishEnd(), l.background(), l.interludes(), rate, l.debris());
    }

    /** Spins the ship with left for 10 updates, lets go for 40; returns {ω after 10, ω after 50}. */
    private static double[] spin(LevelDef level) {
        GameSession session = TestLevels.session(level);
        for (int i = 0; i < 10; i++) {
            session.step(InputFrame.NONE.with(Control.LEFT));
        }
        double spun = session.ship().angularVelocity();
        for (int i = 0; i < 40; i++) {
            session.step(InputFrame.NONE);
        }
        return new double[] {spun, session.ship().angularVelocity()};
    }

    @Test
    void spinDecaysGeometricallyWithTheAssist() {
        LevelDef level = withDamping(TestLevels.weightless("[50, 0]"), RATE);
        double deltaT = EngineDefs.worldConfig(level.scene().world()).deltaT();
        double[] w = spin(level);
        assertTrue(w[0] > 0.1, "the ship was spinning anticlockwise: " + w[0]);
        // Closed form: the torque -c·I·ω is taken at the start of each update and acts for the whole
        // update, so ω(n+1) = ω(n)·(1 - c·deltaT); 40 updates of rounding stay far below 1e-12.
        double expected = w[0] * Math.pow(1.0 - RATE * deltaT, 40);
        assertEquals(expected, w[1], Math.abs(expected) * 1e-12);
    }

    @Test
    void withoutTheAssistTheSpinIsKept() {
        double[] w = spin(TestLevels.weightless("[50, 0]"));
        assertEquals(Double.doubleToLongBits(w[0]), Double.doubleToLongBits(w[1]), "undamped, as the seed plays");
    }

    @Test
    void theAssistIsReadFromTheLevelFileAndChecked() {
        String base = "{ \"format\": \"spacetow-level\", \"version\": 1, \"name\": \"t\","
                + " \"game\": { \"ship\": { \"position\": [0, 0] }, \"payload\": { \"position\": [5, 0] },"
                + " \"finishLine\": { \"start\": [9, -9], \"end\": [9, 9] },"
                + " \"walls\": { \"shapes\": [{ \"kind\": \"chain\", \"closed\": true, \"depth\": 1,"
                + " \"points\": [[-10, -10], [10, -10], [10, 10], [-10, 10]] }] }ASSIST } }";
        assertEquals(0.0, SceneFiles.parseLevel("t.json", base.replace("ASSIST", "")).shipAngularDamping());
        assertEquals(2.5, SceneFiles.parseLevel("t.json",
                base.replace("ASSIST", ", \"assist\": { \"angularDamping\": 2.5 }")).shipAngularDamping());
        FormatException e = assertThrows(FormatException.class, () -> SceneFiles.parseLevel("t.json",
                base.replace("ASSIST", ", \"assist\": { \"angularDamping\": 25 }")));
        assertTrue(e.getMessage().contains("angularDamping must be from 0 to 20.0 per second but was 25.0"),
                e.getMessage());
    }
}
