package spacetow.mcap;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Collectors;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;

/** The MCAP package could be published alone: it imports nothing else from the project. */
class McapIndependenceTest {
    @Test
    void mcapSourcesImportNoOtherProjectPackage() throws IOException {
        Path sources = Path.of(System.getProperty("spacetow.repo.root", ".."), "recorder/mcap/src/main/java/spacetow/mcap");
        List<String> offending;
        try (Stream<Path> files = Files.walk(sources)) {
            offending = files.filter(p -> p.toString().endsWith(".java")).flatMap(McapIndependenceTest::imports)
                    .filter(line -> line.startsWith("import crappy.") || line.startsWith("import static crappy.")
                            || (line.matches("import (static )?spacetow\\..*") && !line.matches("import (static )?spacetow\\.mcap\\..*")))
                    .collect(Collectors.toList());
        }
        assertEquals(List.of(), offending);
    }

    private static Stream<String> imports(Path file) {
        try {
            return Files.readAllLines(file).stream().map(String::trim).filter(l -> l.startsWith("import "))
                    .map(l -> file.getFileName() + ": " + l).map(l -> l.substring(l.indexOf("import ")));
        } catch (IOException e) {
            throw new java.io.UncheckedIOException(e);
        }
    }
}
