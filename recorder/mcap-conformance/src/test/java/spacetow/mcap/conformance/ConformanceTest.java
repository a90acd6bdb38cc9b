package spacetow.mcap.conformance;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.TestFactory;
import spacetow.mcap.McapTestFiles;

/**
 * The official conformance corpus: the streamed reader reproduces every variant's records, the
 * writer reproduces every reference file byte for byte, and the "pad" variants (which come without
 * a file) are written with padding and must read back to their expected records.
 */
class ConformanceTest {
    @TestFactory
    List<DynamicTest> streamedReaderReproducesEveryVariantWithAFile() throws IOException {
        List<DynamicTest> tests = new ArrayList<>();
        for (Path json : McapTestFiles.corpusJsonFiles()) {
            Path mcap = McapTestFiles.mcapFor(json);
            if (Files.exists(mcap)) {
                tests.add(DynamicTest.dynamicTest(mcap.getFileName().toString(), () -> {
                    try (InputStream in = Files.newInputStream(mcap)) {
                        assertEquals(expected(json).get("records"), ConformanceRunner.read(in).get("records"));
                    }
                }));
            }
        }
        assertTrue(tests.size() >= 100, "expected the corpus to hold at least 100 reference files, found " + tests.size());
        return tests;
    }

    @TestFactory
    List<DynamicTest> writerReproducesEveryReferenceFileByteForByte() throws IOException {
        List<DynamicTest> tests = new ArrayList<>();
        for (Path json : McapTestFiles.corpusJsonFiles()) {
            Path mcap = McapTestFiles.mcapFor(json);
            if (Files.exists(mcap)) {
                tests.add(DynamicTest.dynamicTest(mcap.getFileName().toString(), () -> {
                    ByteArrayOutputStream out = new ByteArrayOutputStream();
                    ConformanceRunner.write(expected(json), out);
                    assertArrayEquals(Files.readAllBytes(mcap), out.toByteArray());
                }));
            }
        }
        return tests;
    }

    @TestFactory
    List<DynamicTest> paddedVariantsReadBackToTheirRecords() throws IOException {
        List<DynamicTest> tests = new ArrayList<>();
        for (Path json : McapTestFiles.corpusJsonFiles()) {
            if (json.getFileName().toString().contains("-pad")) {
                tests.add(DynamicTest.dynamicTest(json.getFileName().toString(), () -> {
                    JsonNode expected = expected(json);
                    ByteArrayOutputStream out = new ByteArrayOutputStream();
                    ConformanceRunner.write(expected, out);
                    JsonNode actual = ConformanceRunner.read(new ByteArrayInputStream(out.toByteArray()));
                    assertEquals(expected.get("records"), actual.get("records"));
                }));
            }
        }
        assertTrue(tests.size() >= 100, "expected at least 100 pad variants, found " + tests.size());
        return tests;
    }

    private static JsonNode expected(Path json) throws IOException {
        return ConformanceJson.MAPPER.readTree(json.toFile());
    }
}
