// Graph tools of thesis §4.3: adjacency, degree, incidence, weights, Laplacians, connectivity.

#include "FormationTestSupport.h"

#include "formation/InteractionGraph.h"

#include <Eigen/Eigenvalues>
#include <QtTest>

#include <cmath>
#include <numbers>

using namespace swarm::formation;

namespace {

bool matricesEqual(const Eigen::MatrixXd &a, const Eigen::MatrixXd &b, double tol = 1e-12)
{
    return a.rows() == b.rows() && a.cols() == b.cols() && (a - b).cwiseAbs().maxCoeff() <= tol;
}

} // namespace

class TestFormationGraph : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void pathGraphMatrices();
    void pathGraphEigenvalues_data();
    void pathGraphEigenvalues();
    void weightedLaplacianIsBWBt();
    void directedChain();
    void connectivity_data();
    void connectivity();
    void createRejectsBadEdges_data();
    void createRejectsBadEdges();
};

void TestFormationGraph::pathGraphMatrices()
{
    const InteractionGraph g = InteractionGraph::path(4); // edges (0,1), (1,2), (2,3)
    Eigen::MatrixXd a(4, 4);
    a << 0, 1, 0, 0, //
        1, 0, 1, 0,  //
        0, 1, 0, 1,  //
        0, 0, 1, 0;
    QVERIFY(matricesEqual(g.adjacency(), a));
    QVERIFY(matricesEqual(g.symmetricAdjacency(), a));
    QVERIFY(matricesEqual(g.degree(), Eigen::Vector4d(1, 2, 2, 1).asDiagonal().toDenseMatrix()));
    Eigen::MatrixXd b(4, 3); // +1 at the edge's first node, -1 at its second
    b << 1, 0, 0,            //
        -1, 1, 0,            //
        0, -1, 1,            //
        0, 0, -1;
    QVERIFY(matricesEqual(g.incidence(), b));
    Eigen::MatrixXd l(4, 4);
    l << 1, -1, 0, 0, //
        -1, 2, -1, 0, //
        0, -1, 2, -1, //
        0, 0, -1, 1;
    QVERIFY(matricesEqual(g.laplacian(), l));
    QVERIFY(matricesEqual(g.laplacian(), b * b.transpose())); // L = D - A = B B^T
    QVERIFY(matricesEqual(g.weights(), Eigen::MatrixXd::Identity(3, 3)));
    FORMATION_COMPARE_NEAR(g.laplacian().rowwise().sum().cwiseAbs().maxCoeff(), 0.0, 0.0);
}

void TestFormationGraph::pathGraphEigenvalues_data()
{
    QTest::addColumn<int>("n");
    for (const int n : {2, 3, 5, 8})
        QTest::addRow("P%d", n) << n;
}

void TestFormationGraph::pathGraphEigenvalues()
{
    // The Laplacian of the path P_n has eigenvalues 2 - 2 cos(k pi / n), k = 0..n-1: positive
    // semidefinite with one zero eigenvalue (§4.3), lambda_2 = 2 - 2 cos(pi / n).
    QFETCH(int, n);
    const InteractionGraph g = InteractionGraph::path(n);
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(g.laplacian());
    for (int k = 0; k < n; ++k)
        FORMATION_COMPARE_NEAR(solver.eigenvalues()(k),
                               2.0 - 2.0 * std::cos(k * std::numbers::pi / n), 1e-12);
    FORMATION_COMPARE_NEAR(g.algebraicConnectivity(), 2.0 - 2.0 * std::cos(std::numbers::pi / n),
                           1e-12);
}

void TestFormationGraph::weightedLaplacianIsBWBt()
{
    const InteractionGraph g(4, false, {{0, 1, 2.0}, {1, 2, 0.5}, {2, 0, 1.5}, {2, 3, 3.0}});
    const Eigen::MatrixXd lw = g.weightedLaplacian();
    QVERIFY(matricesEqual(lw, g.incidence() * g.weights() * g.incidence().transpose()));
    FORMATION_COMPARE_NEAR(lw.rowwise().sum().cwiseAbs().maxCoeff(), 0.0, 1e-15);
    FORMATION_COMPARE_NEAR(lw(2, 2), 0.5 + 1.5 + 3.0, 0.0);
    FORMATION_COMPARE_NEAR(lw(0, 1), -2.0, 0.0);
    QVERIFY(matricesEqual(g.laplacian(), g.degree() - g.adjacency()));
}

void TestFormationGraph::directedChain()
{
    const InteractionGraph g = InteractionGraph::chain(4); // i follows i-1
    QVERIFY(g.isDirected());
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(4, 4);
    a(1, 0) = a(2, 1) = a(3, 2) = 1.0;
    QVERIFY(matricesEqual(g.adjacency(), a));
    QVERIFY(matricesEqual(g.symmetricAdjacency(), InteractionGraph::path(4).adjacency()));
    QVERIFY(matricesEqual(g.degree(), Eigen::Vector4d(0, 1, 1, 1).asDiagonal().toDenseMatrix()));
    FORMATION_COMPARE_NEAR(g.laplacian().rowwise().sum().cwiseAbs().maxCoeff(), 0.0, 0.0);
    // B B^T of a directed graph is the Laplacian of its undirected version, not D_out - A.
    QVERIFY(matricesEqual(g.incidence() * g.incidence().transpose(),
                          InteractionGraph::path(4).laplacian()));
    QVERIFY(!matricesEqual(g.laplacian(), InteractionGraph::path(4).laplacian()));

    QVERIFY(g.isConnected());
    QVERIFY(!g.isStronglyConnected());
    QVERIFY(g.nodesNotReaching({0}).empty()); // every chain ends at drone 0
    QCOMPARE(g.nodesNotReaching({3}), (std::vector<int>{0, 1, 2}));
    FORMATION_COMPARE_NEAR(g.algebraicConnectivity(), 2.0 - 2.0 * std::cos(std::numbers::pi / 4),
                           1e-12);

    const InteractionGraph ring(3, true, {{0, 1, 1.0}, {1, 2, 1.0}, {2, 0, 1.0}});
    QVERIFY(ring.isStronglyConnected());
}

void TestFormationGraph::connectivity_data()
{
    QTest::addColumn<int>("n");
    QTest::addColumn<bool>("directed");
    QTest::addColumn<QList<int>>("edgePairs");
    QTest::addColumn<bool>("connected");
    QTest::addColumn<double>("lambda2");
    QTest::newRow("K4") << 4 << false << QList<int>{0, 1, 0, 2, 0, 3, 1, 2, 1, 3, 2, 3} << true
                        << 4.0;
    QTest::newRow("C4") << 4 << false << QList<int>{0, 1, 1, 2, 2, 3, 3, 0} << true << 2.0;
    QTest::newRow("star4") << 4 << false << QList<int>{0, 1, 0, 2, 0, 3} << true << 1.0;
    QTest::newRow("two-pairs") << 4 << false << QList<int>{0, 1, 2, 3} << false << 0.0;
    QTest::newRow("isolated") << 3 << false << QList<int>{0, 1} << false << 0.0;
    QTest::newRow("directed-weak") << 3 << true << QList<int>{1, 0, 1, 2} << true << 1.0;
    QTest::newRow("single") << 1 << false << QList<int>{} << true << 0.0;
}

void TestFormationGraph::connectivity()
{
    QFETCH(int, n);
    QFETCH(bool, directed);
    QFETCH(QList<int>, edgePairs);
    QFETCH(bool, connected);
    QFETCH(double, lambda2);
    std::vector<GraphEdge> edges;
    for (qsizetype k = 0; k + 1 < edgePairs.size(); k += 2)
        edges.push_back({edgePairs[k], edgePairs[k + 1], 1.0});
    const auto g = InteractionGraph::create(n, directed, edges);
    QVERIFY(g.ok());
    QCOMPARE(g->isConnected(), connected);
    FORMATION_COMPARE_NEAR(g->algebraicConnectivity(), lambda2, 1e-12);
    QCOMPARE(g->algebraicConnectivity() > 1e-9, connected && n > 1);
}

void TestFormationGraph::createRejectsBadEdges_data()
{
    QTest::addColumn<bool>("directed");
    QTest::addColumn<QList<int>>("edgePairs");
    QTest::addColumn<double>("lastWeight");
    QTest::addColumn<QString>("where");
    QTest::addColumn<QString>("what");
    QTest::newRow("out-of-range") << false << QList<int>{0, 1, 1, 4} << 1.0
                                  << QStringLiteral("formation.graph.edges[1]")
                                  << QStringLiteral("drone 4 is not in the swarm");
    QTest::newRow("self-loop") << true << QList<int>{2, 2} << 1.0
                               << QStringLiteral("formation.graph.edges[0]")
                               << QStringLiteral("cannot follow itself");
    QTest::newRow("repeated") << true << QList<int>{0, 1, 0, 1} << 1.0
                              << QStringLiteral("formation.graph.edges[1]")
                              << QStringLiteral("repeats");
    QTest::newRow("undirected-reverse")
        << false << QList<int>{0, 1, 1, 0} << 1.0 << QStringLiteral("formation.graph.edges[1]")
        << QStringLiteral("repeats");
    QTest::newRow("zero-weight") << false << QList<int>{0, 1, 1, 2} << 0.0
                                 << QStringLiteral("formation.graph.edges[1]")
                                 << QStringLiteral("weight");
    QTest::newRow("nan-weight") << false << QList<int>{0, 1}
                                << std::numeric_limits<double>::quiet_NaN()
                                << QStringLiteral("formation.graph.edges[0]")
                                << QStringLiteral("weight");
}

void TestFormationGraph::createRejectsBadEdges()
{
    QFETCH(bool, directed);
    QFETCH(QList<int>, edgePairs);
    QFETCH(double, lastWeight);
    QFETCH(QString, where);
    QFETCH(QString, what);
    std::vector<GraphEdge> edges;
    for (qsizetype k = 0; k + 1 < edgePairs.size(); k += 2) {
        const bool last = k + 3 >= edgePairs.size();
        edges.push_back({edgePairs[k], edgePairs[k + 1], last ? lastWeight : 1.0});
    }
    const auto g = InteractionGraph::create(4, directed, edges);
    QVERIFY(!g.ok());
    QCOMPARE(g.error().where, where);
    QVERIFY2(g.error().what.contains(what), qPrintable(g.error().what));
}

QTEST_GUILESS_MAIN(TestFormationGraph)
#include "tst_formation_graph.moc"
