package spacetow.game;

import java.util.List;
import spacetow.level.LevelDef;
import spacetow.level.SceneFiles;

/** Small levels for rule tests: an open box far larger than the action, so nothing touches a wall unless meant to. */
final class TestLevels {
    private TestLevels() {
    }

    /**
     * A 200 × 200 box with the given gravity, ship start, payload start and finish line, plus any
     * extra wall shapes (JSON objects, comma-separated) and interludes (JSON array body).
     */
    static LevelDef open(String gravity, String ship, String payload, String finish, String extraWalls,
            String interludes) {
        String walls = "{ \"kind\": \"chain\", \"closed\": true, \"depth\": 1,"
                + " \"points\": [[-100, -100], [100, -100], [100, 100], [-100, 100]] }"
                + (extraWalls.isEmpty() ? "" : ", " + extraWalls);
        String text = "{ \"format\": \"spacetow-level\", \"version\": 1, \"name\": \"test\","
                + " \"world\": { \"gravity\": " + gravity + " },"
                + " \"game\": { \"ship\": { \"position\": " + ship + " },"
                + " \"payload\": { \"position\": " + payload + " },"
                + " \"finishLine\": " + finish + ","
                + " \"walls\": { \"shapes\": [" + walls + "] },"
                + " \"interludes\": [" + interludes + "] } }";
        return SceneFiles.parseLevel("test.json", text);
    }

    /** Zero gravity, ship at the origin, payload at {@code payload}, finish line far away. */
    static LevelDef weightless(String payload) {
        return open("[0, 0]", "[0, 0]", payload, "{ \"start\": [90, -90], \"end\": [90, 90] }", "", "");
    }

    static GameSession session(LevelDef level) {
        return new GameSession(List.of(level), 0, 1L);
    }
}
