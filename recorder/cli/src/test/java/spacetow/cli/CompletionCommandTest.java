package spacetow.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code spacetow completion bash|zsh}: a script that a real bash sources and completes commands and options with. */
class CompletionCommandTest {
    @TempDir
    Path dir;

    @Test
    void bashAndZshGetTheScriptAndOtherShellsAreBadInput() {
        CliRun bash = CliRun.run("completion", "bash");
        assertEquals(ExitCode.OK, bash.code(), bash.err());
        assertTrue(bash.out().contains("complete -F _complete_spacetow"), bash.out());
        CliRun zsh = CliRun.run("completion", "ZSH");
        assertEquals(ExitCode.OK, zsh.code(), zsh.err());
        assertTrue(zsh.out().contains("bashcompinit"), "zsh loads bash completion first");
        CliRun fish = CliRun.run("completion", "fish");
        assertEquals(ExitCode.BAD_INPUT, fish.code());
        assertEquals("spacetow: SHELL must be bash or zsh but was 'fish'", fish.err().strip());
    }

    /** Completes {@code words} (the last one partial) in bash with the generated script sourced. */
    private String complete(String... words) throws IOException, InterruptedException {
        Path script = Files.writeString(dir.resolve("spacetow.bash"), CliRun.run("completion", "bash").out());
        String array = String.join(" ", java.util.Arrays.stream(words).map(w -> "'" + w + "'").toList());
        String program = "source " + script + "; COMP_WORDS=(" + array + "); COMP_CWORD=" + (words.length - 1)
                + "; COMP_LINE='" + String.join(" ", words) + "'; COMP_POINT=${#COMP_LINE}; _complete_spacetow;"
                + " printf '%s\\n' \"${COMPREPLY[@]}\"";
        Process bash;
        try {
            bash = new ProcessBuilder("bash", "-c", program).redirectErrorStream(true).start();
        } catch (IOException e) {
            assumeTrue(false, "no bash here");
            throw e;
        }
        String out = new String(bash.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        assertTrue(bash.waitFor(30, TimeUnit.SECONDS));
        assertEquals(0, bash.exitValue(), out);
        return out;
    }

    @Test
    void bashCompletesCommandsSubcommandsAndOptions() throws IOException, InterruptedException {
        assertEquals(List.of("record", "render", "replay"), complete("spacetow", "re").lines().sorted().toList());
        assertEquals(List.of("recover"), complete("spacetow", "mcap", "rec").lines().toList());
        assertTrue(complete("spacetow", "record", "--").lines().toList().containsAll(List.of("--out", "--force",
                "--level", "--input")), "record's options");
        assertEquals(List.of("bash", "zsh"), complete("spacetow", "completion", "").lines().sorted().toList());
    }
}
