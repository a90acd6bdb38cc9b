package spacetow.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Map;
import java.util.concurrent.TimeUnit;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import spacetow.golden.GoldenFixtures;

/**
 * Runs the walkthrough of docs/golden.md line by line in a scratch repository holding
 * level1-crash: every {@code $ ./spacetow ...} line in-process (with {@code --root} added and
 * {@code answer X} typed at the prompt), every other {@code $} line in a shell; each must exit as its {@code # exit N} says.
 */
class GoldenWalkthroughTest {
    static final Pattern STEP = Pattern.compile("^\\$ (.*?)\\s+# exit (\\d+)(?:, answer (\\w+))?$");

    @TempDir
    Path dir;

    /** The {@code $} lines of the first sh block after the walkthrough heading. */
    static List<String> steps() throws IOException {
        String doc = Files.readString(GoldenFixtures.repo().root().resolve("docs/golden.md"));
        int heading = doc.indexOf("## Walkthrough");
        int start = doc.indexOf("```sh\n", heading) + "```sh\n".length();
        String block = doc.substring(start, doc.indexOf("```", start));
        List<String> steps = new ArrayList<>();
        for (String line : block.split("\n")) {
            if (line.startsWith("$ ")) {
                steps.add(line);
            }
        }
        return steps;
    }

    @Test
    void theDocumentedLoopRunsEndToEnd() throws Exception {
        GoldenFixtures.copy(dir, "level1-crash");
        shell("git init -q && git config user.email dev@example.invalid && git config user.name dev"
                + " && git add -A && git commit -q -m goldens");
        List<String> steps = steps();
        assertTrue(steps.size() >= 5, "the walkthrough has its steps: " + steps);
        List<String> kinds = new ArrayList<>();
        for (String step : steps) {
            Matcher m = STEP.matcher(step);
            assertTrue(m.matches(), "a walkthrough line says its exit code: " + step);
            int expected = Integer.parseInt(m.group(2));
            String command = m.group(1);
            String output;
            int code;
            if (command.contains("./spacetow ")) {
                GoldenCli r = spacetow(command, m.group(3));
                code = r.code();
                output = r.out() + r.err();
                kinds.add(command.replaceFirst(".*\\./spacetow golden (\\w+).*", "$1"));
            } else {
                String[] r = shell(command);
                code = Integer.parseInt(r[0]);
                output = r[1];
                kinds.add(command.split(" ")[0]);
            }
            assertEquals(expected, code, step + "\n" + output);
        }
        assertEquals(List.of("sed", "verify", "pending", "review", "verify", "pending", "git"), kinds);
        assertFalse(Files.exists(dir.resolve("golden/.pending")));
        assertEquals("", shell("git status --porcelain golden/")[1], "the accepted golden is committed");
        assertEquals("2", shell("git rev-list --count HEAD")[1].strip());
    }

    private GoldenCli spacetow(String command, String answer) {
        List<String> args = new ArrayList<>(Arrays.asList(command.replaceFirst("^\\./spacetow ", "").split("\\s+")));
        args.addAll(List.of("--root", dir.toString()));
        return GoldenCli.answering(Map.of(), answer == null ? null : answer + "\n", args.toArray(String[]::new));
    }

    /** Runs {@code command} with sh in the scratch repository: {exit code, output}. */
    private String[] shell(String command) throws IOException, InterruptedException {
        Process p = new ProcessBuilder("sh", "-c", command).directory(dir.toFile()).redirectErrorStream(true).start();
        String output = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        assertTrue(p.waitFor(60, TimeUnit.SECONDS), command);
        return new String[] {Integer.toString(p.exitValue()), output};
    }
}
