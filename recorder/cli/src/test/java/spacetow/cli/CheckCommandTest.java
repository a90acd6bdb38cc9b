package spacetow.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import spacetow.level.SceneDef;
import spacetow.level.SceneFiles;

/**
 * {@code spacetow check} reads scene and level files as the commands that run them do: a line per
 * valid file with what it holds, and the first mistake as the one error line, exit 2.
 */
class CheckCommandTest {
    @TempDir
    Path dir;

    private static Path repo(String relative) {
        return Path.of(System.getProperty("spacetow.repo.root", "..")).resolve(relative).toAbsolutePath().normalize();
    }

    @Test
    void aValidSceneAndAValidLevelGetALineEach() throws IOException {
        Path scene = repo("fixtures/scenes/joints.json");
        Path level = Files.writeString(dir.resolve("level1.json"),
                Files.readString(repo("game/src/main/resources/spacetow/levels/level1.json")));
        CliRun r = CliRun.run("check", scene.toString(), level.toString());
        assertEquals(ExitCode.OK, r.code(), r.err());
        SceneDef joints = SceneFiles.readScene(scene);
        String[] lines = r.out().split("\n");
        assertEquals(2, lines.length, r.out());
        assertEquals(scene + ": scene '" + joints.name() + "', " + joints.bodies().size() + " bodies, "
                + joints.connectors().size() + " connectors, " + joints.joints().size() + " joints", lines[0]);
        assertTrue(lines[1].startsWith(level + ": level '"), lines[1]);
    }

    @Test
    void aLevelFileIsCheckedWithItsGamePart() throws IOException {
        String text = Files.readString(repo("game/src/main/resources/spacetow/levels/level1.json"));
        Path level = Files.writeString(dir.resolve("broken.json"), text.replaceFirst("\"ship\"", "\"shipp\""));
        CliRun r = CliRun.run("check", level.toString());
        assertEquals(ExitCode.BAD_INPUT, r.code(), r.out());
        assertTrue(r.err().startsWith("spacetow: broken.json:"), r.err());
        assertTrue(r.err().contains("missing field 'ship' in game"), r.err());
    }

    @Test
    void theFirstMistakeIsTheErrorAfterTheValidFilesBeforeIt() throws IOException {
        Path good = repo("fixtures/scenes/pendulum.json");
        Path bad = Files.writeString(dir.resolve("bad.json"), "{\"format\":\"crappy-scene\",\"version\":1,\"name\":\"b\","
                + "\"bodies\":[{\"type\":\"dynamic\",\"density\":-1,\"shape\":{\"kind\":\"circle\",\"radius\":1}}]}");
        CliRun r = CliRun.run("check", good.toString(), bad.toString());
        assertEquals(ExitCode.BAD_INPUT, r.code());
        assertTrue(r.out().startsWith(good + ": scene "), r.out());
        assertEquals("spacetow: bad.json:1:87: bodies[0].density must be >= 0 but was -1", r.err().strip());
    }
}
