package spacetow.golden;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.TestFactory;

/**
 * The golden suite (docs/golden.md): one test per manifest entry, named level/trace, that
 * re-simulates the entry and fails with the first divergence and the commands to reproduce,
 * inspect and accept it; plus one test that golden/ holds nothing the manifest does not list.
 *
 * <p>With {@code -Dgolden.update=true} each test re-records its golden instead (atomically,
 * printing what changed), refused when the {@code CI} environment variable is set.
 */
class GoldenSuiteTest {
    static final String UPDATE_PROPERTY = "golden.update";

    @TestFactory
    List<DynamicTest> goldens() {
        GoldenRepo repo = GoldenFixtures.repo();
        boolean update = Boolean.getBoolean(UPDATE_PROPERTY);
        List<DynamicTest> tests = new ArrayList<>();
        for (GoldenEntry entry : repo.manifest().entries()) {
            tests.add(DynamicTest.dynamicTest(entry.label(), () -> {
                if (update) {
                    update(repo, entry);
                } else {
                    GoldenResult result = new GoldenVerifier(repo).verify(entry);
                    if (!result.ok()) {
                        fail(result.status() + " " + result.details());
                    }
                }
            }));
        }
        tests.add(DynamicTest.dynamicTest("golden/ holds only manifest entries", () -> {
            List<String> orphans = repo.orphans();
            assertTrue(orphans.isEmpty(), "files in golden/ that the manifest does not list (delete them or add"
                    + " entries): " + orphans);
        }));
        return tests;
    }

    private static void update(GoldenRepo repo, GoldenEntry entry) throws Exception {
        GoldenUpdater.refuseUnderCi(System.getenv());
        GoldenUpdater.Outcome outcome = new GoldenUpdater(repo).update(entry);
        System.out.println(entry.label() + ": " + outcome.change());
        if (outcome.change() == GoldenUpdater.Change.CHANGED) {
            System.out.println(spacetow.trace.diff.DiffText.render(outcome.report()));
        }
        assertEquals(true, new GoldenVerifier(repo).verify(entry).ok(), entry.label() + " does not verify after update");
    }
}
