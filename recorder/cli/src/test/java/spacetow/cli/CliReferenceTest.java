package spacetow.cli;

import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;

/**
 * docs/cli.md's command reference is the command tree's own help: this test fails when the
 * document is stale. Regenerate it with
 * {@code mvn -o -q test -pl recorder/cli -am -Dtest=CliReferenceTest -Dsurefire.failIfNoSpecifiedTests=false -Dspacetow.docs.write=true}.
 */
class CliReferenceTest {
    private static final Path DOC = Path.of(System.getProperty("spacetow.repo.root", "../..")).resolve("docs/cli.md");

    @Test
    void theReferenceInDocsIsTheCommandTreesHelp() throws IOException {
        String doc = Files.readString(DOC, StandardCharsets.UTF_8);
        int marker = doc.indexOf(CliReference.MARKER);
        assertTrue(marker >= 0, DOC + " has no marker line: " + CliReference.MARKER);
        String head = doc.substring(0, marker + CliReference.MARKER.length()) + "\n";
        String expected = head + CliReference.markdown();
        if (expected.equals(doc)) {
            return;
        }
        if (Boolean.getBoolean("spacetow.docs.write")) {
            Files.writeString(DOC, expected, StandardCharsets.UTF_8);
            return;
        }
        fail(DOC + " is stale: its command reference differs from the commands' help; regenerate it (see this"
                + " test's comment)");
    }
}
